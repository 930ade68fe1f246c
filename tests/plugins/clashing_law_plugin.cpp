// A plugin whose law takes a built-in law's name (leg_pid): the loader must refuse it whole.
#include <stewartlab/laws/law_plugin.hpp>

namespace {

std::vector<stewartlab::LawEntry> laws() {
  stewartlab::LawEntry entry = stewartlab::law_registry().find("tsmc_prototype");
  entry.name = "leg_pid";
  return {entry};
}

}  // namespace

STEWARTLAB_LAW_PLUGIN(laws)
