add_executable(stewartlab-cli
  stewartlab/main.cpp
  stewartlab/cli_support.cpp
  stewartlab/crosscheck_output.cpp
  stewartlab/export_command.cpp
  stewartlab/info_command.cpp
  stewartlab/law_library_options.cpp
  stewartlab/laws_command.cpp
  stewartlab/merge_command.cpp
  stewartlab/model_command.cpp
  stewartlab/progress_display.cpp
  stewartlab/search_command.cpp
  stewartlab/simulate_command.cpp
  stewartlab/study_command.cpp
  stewartlab/study_output.cpp
  stewartlab/study_override_options.cpp
  stewartlab/study_summary.cpp
)
# Python laws (--python-law): python/bindings/CMakeLists.txt adds the embedded interpreter when
# the bindings are built.
if(NOT (STEWARTLAB_BUILD_PYTHON AND NOT STEWARTLAB_SANITIZE))
  target_sources(stewartlab-cli PRIVATE stewartlab/python_law_host_none.cpp)
endif()
set_target_properties(stewartlab-cli PROPERTIES OUTPUT_NAME stewartlab)
# `stewartlab export` runs the Python package's exporter (one reader of the results file).
set(STEWARTLAB_ANALYSIS_PYTHON /usr/bin/python3 CACHE FILEPATH
  "Python interpreter with h5py, NumPy, SciPy and pandas that `stewartlab export` runs")
target_compile_options(stewartlab-cli PRIVATE ${STEWARTLAB_WARNINGS})
target_compile_definitions(stewartlab-cli PRIVATE
  STEWARTLAB_VERSION="${PROJECT_VERSION}"
  STEWARTLAB_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/models/mathworks-stewart.toml"
  STEWARTLAB_DEFAULT_STUDY="${PROJECT_SOURCE_DIR}/studies/paper.toml"
  STEWARTLAB_PAPER_TABLE="${PROJECT_SOURCE_DIR}/data/paper-table1.csv"
  STEWARTLAB_PYTHON_PACKAGE_DIR="${PROJECT_SOURCE_DIR}/python"
  STEWARTLAB_ANALYSIS_PYTHON="${STEWARTLAB_ANALYSIS_PYTHON}")
# Law plugins (stewartlab/laws/law_plugin.hpp) link none of the library: they call the command's
# copy, so the command keeps every object of it (whole archive) and exports its symbols.
set_target_properties(stewartlab-cli PROPERTIES ENABLE_EXPORTS ON
  # Installed, it keeps the path of the Simbody it was built against: the system's (Debian's,
  # without NDEBUG) would be found instead and crash it.
  INSTALL_RPATH_USE_LINK_PATH ON)
target_link_libraries(stewartlab-cli PRIVATE stewartlab::stewartlab stewartlab::mpi
  Boost::program_options nlohmann_json::nlohmann_json)
# The whole archive ahead of the objects (stewartlab::mpi links the library too, without the
# feature, which CMake's WHOLE_ARCHIVE feature would refuse); its later mention adds nothing.
target_link_options(stewartlab-cli PRIVATE
  "LINKER:--whole-archive" "$<TARGET_FILE:stewartlab>" "LINKER:--no-whole-archive")
install(TARGETS stewartlab-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
