add_executable(stewartlab-cli
  stewartlab/main.cpp
  stewartlab/cli_support.cpp
  stewartlab/crosscheck_output.cpp
  stewartlab/export_command.cpp
  stewartlab/info_command.cpp
  stewartlab/laws_command.cpp
  stewartlab/merge_command.cpp
  stewartlab/model_command.cpp
  stewartlab/progress_display.cpp
  stewartlab/simulate_command.cpp
  stewartlab/study_command.cpp
  stewartlab/study_output.cpp
  stewartlab/study_summary.cpp
)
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
target_link_libraries(stewartlab-cli PRIVATE
  stewartlab::stewartlab stewartlab::mpi Boost::program_options nlohmann_json::nlohmann_json)
install(TARGETS stewartlab-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
