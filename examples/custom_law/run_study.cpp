// custom_law_study STUDY.toml --out F.h5: runs a study whose controllers may name the laws this
// program registers (pd_gravity_law.cpp) as well as the built-in ones, into one results file
// that `stewartlab info` and the report read like any other.
#include <iomanip>
#include <iostream>
#include <stewartlab/error.hpp>
#include <stewartlab/results/results_file.hpp>
#include <stewartlab/parsers/study_file.hpp>
#include <stewartlab/runner/study_runner.hpp>
#include <string>

int main(int argc, char** argv) {
  if (argc != 4 || std::string(argv[2]) != "--out") {
    std::cerr << "usage: custom_law_study STUDY.toml --out F.h5\n";
    return 2;
  }
  try {
    const stewartlab::LoadedStudy study = stewartlab::load_study(argv[1]);
    stewartlab::StudyOptions options;
    options.out = argv[3];
    options.overwrite = true;
    stewartlab::run_study(study, options);
    // Trial 0's tracking, per controller, read back from the file: the sum of the six axes'
    // ITSE (m^2 s and rad^2 s).
    const stewartlab::ResultsSummary results = stewartlab::read_results_summary(options.out);
    for (const auto& c : results.controllers) {
      std::cout << std::left << std::setw(20) << c.name << std::setw(20) << c.law << "ITSE sum "
                << c.itse.at(0).sum() << "\n";
    }
    return 0;
  } catch (const stewartlab::InputError& err) {
    std::cerr << "custom_law_study: error: " << err.what() << "\n";
    return 2;
  } catch (const std::exception& err) {
    std::cerr << "custom_law_study: failed: " << err.what() << "\n";
    return 1;
  }
}
