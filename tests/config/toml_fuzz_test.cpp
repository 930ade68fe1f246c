// A seeded mutation loop over the TOML readers: the project's own model and study files, each
// mutated a few hundred times (numbers swapped for extreme ones, bytes flipped, spans deleted,
// lines repeated, TOML punctuation inserted) must load or fail with InputError or
// KinematicsError, never anything else (and, in the sanitizer build, never touch memory it
// should not). Deterministic: the same mutants on every run; bounded in time as well.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "stewartlab/error.hpp"
#include "stewartlab/parsers/model_file.hpp"
#include "stewartlab/parsers/study_file.hpp"

namespace stewartlab {
namespace {

const char* const kNumbers[] = {"nan",
                                "inf",
                                "-inf",
                                "1e308",
                                "-1e308",
                                "0",
                                "-0.0",
                                "1e-320",
                                "9223372036854775807",
                                "-9223372036854775808",
                                "4294967297",
                                "2147483648",
                                "-1",
                                "1e999",
                                "0x10",
                                "1_000"};
const std::string kPunctuation[] = {
    "[", "]",       "=", "\"", "\n", "[x]\n", "extends = \".\"\n", "{}", ",",
    "#", "[[a]]\n", "'", "\\", "\t", "\xff",  std::string(1, '\0')};

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

template <class T, std::size_t N>
const T& pick(const T (&items)[N], std::mt19937_64& rng) {
  return items[std::uniform_int_distribution<std::size_t>(0, N - 1)(rng)];
}

std::string mutate(std::string text, std::mt19937_64& rng) {
  auto position = [&] {
    return std::uniform_int_distribution<std::size_t>(0, text.empty() ? 0 : text.size() - 1)(rng);
  };
  const int edits = std::uniform_int_distribution<int>(1, 3)(rng);
  for (int e = 0; e < edits && !text.empty(); ++e) {
    const std::size_t at = position();
    switch (std::uniform_int_distribution<int>(0, 4)(rng)) {
      case 0: {  // a number for an extreme one
        const std::size_t start = text.find_first_of("0123456789", at);
        if (start == std::string::npos) break;
        const std::size_t end = text.find_first_not_of("0123456789.e-+", start);
        text.replace(start, (end == std::string::npos ? text.size() : end) - start,
                     pick(kNumbers, rng));
        break;
      }
      case 1:  // a flipped byte
        text[at] =
            static_cast<char>(text[at] ^ (1 << std::uniform_int_distribution<int>(0, 7)(rng)));
        break;
      case 2:  // a deleted span
        text.erase(at, std::uniform_int_distribution<std::size_t>(1, 40)(rng));
        break;
      case 3: {  // a repeated line
        const std::size_t start = text.rfind('\n', at);
        const std::size_t from = start == std::string::npos ? 0 : start + 1;
        const std::size_t end = text.find('\n', at);
        const std::string line = text.substr(from, end == std::string::npos ? end : end - from + 1);
        text.insert(from, line);
        break;
      }
      default:  // inserted punctuation
        text.insert(at, pick(kPunctuation, rng));
    }
  }
  return text;
}

int iterations() {
  const char* env = std::getenv("STEWARTLAB_FUZZ_ITERATIONS");
  return env ? std::atoi(env) : 150;
}

constexpr double kTimeBudget = 60.0;  // s for the whole loop, on a loaded or instrumented build

void fuzz(const std::filesystem::path& seed, bool is_study) {
  const std::string original = read(seed);
  ASSERT_FALSE(original.empty()) << seed;
  // Written beside the original, so that relative paths (model, extends) still resolve.
  const auto mutant_path =
      seed.parent_path() / (".fuzz-" + std::to_string(getpid()) + "-" + seed.filename().string());
  std::mt19937_64 rng(std::hash<std::string>{}(seed.filename().string()));
  const auto start = std::chrono::steady_clock::now();
  int loaded = 0, refused = 0;
  for (int k = 0; k < iterations(); ++k) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
        kTimeBudget) {
      break;
    }
    const std::string text = mutate(original, rng);
    std::ofstream(mutant_path, std::ios::binary) << text;
    try {
      if (is_study) {
        load_study(mutant_path.string());
      } else {
        load_platform_model(mutant_path.string());
      }
      ++loaded;
    } catch (const InputError&) {
      ++refused;
    } catch (const KinematicsError&) {
      ++refused;
    } catch (const std::exception& err) {
      ADD_FAILURE() << seed.filename() << " mutant " << k << ": " << err.what() << "\n" << text;
    }
  }
  std::filesystem::remove(mutant_path);
  EXPECT_GT(refused, 0) << "no mutant was refused: the mutations do nothing";
  ::testing::Test::RecordProperty("loaded", loaded);
}

TEST(TomlFuzz, ModelFilesLoadOrGiveInputErrors) {
  fuzz(STEWARTLAB_SOURCE_DIR "/models/mathworks-stewart.toml", false);
}

TEST(TomlFuzz, StudyFilesLoadOrGiveInputErrors) {
  for (const char* name :
       {"studies/paper.toml", "studies/robustness.toml", "tests/data/short-study.toml"}) {
    fuzz(std::filesystem::path(STEWARTLAB_SOURCE_DIR) / name, true);
  }
}

}  // namespace
}  // namespace stewartlab
