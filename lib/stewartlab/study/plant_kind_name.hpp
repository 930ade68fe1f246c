#pragma once
// A plant's name as the study file's plant.type spells it (parsers/study_file.cpp reads it).
#include "stewartlab/study/study_spec.hpp"

namespace stewartlab {

inline const char* plant_kind_name(PlantKind kind) {
  switch (kind) {
    case PlantKind::simbody: return "simbody";
    case PlantKind::task_space: return "task_space";
    case PlantKind::plate: return "plate";
  }
  return "?";
}

}  // namespace stewartlab
