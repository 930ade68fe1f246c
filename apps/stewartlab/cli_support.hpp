#pragma once
// Shared pieces of the `stewartlab` subcommands: option value parsing, JSON conversion and the
// error/exit-code policy (exit 2: invalid input of any kind; exit 1: a failure while running).
#include <boost/program_options.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stewartlab/types.hpp"

namespace stewartlab::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitInvalidInput = 2;

// Task axis names, in the order of q.
constexpr const char* kTaskAxes[] = {"X", "Y", "Z", "alpha", "beta", "gamma"};

// The median of the values that are not NaN (NaN if there are none).
double median(std::vector<double> values);

// Parses "v1,v2,...,v6" given to `option`; throws InputError naming the option and the item.
Vec6 parse_vec6(const std::string& option, const std::string& text);

// The value of option `name`, which may not be empty: the study's overrides read an empty
// string as "not given", so `--plant ''` would be ignored. Throws InputError saying `expected`.
std::string non_empty_option(const boost::program_options::variables_map& vm,
                             const std::string& name, const std::string& expected);

// "a,b,c" given to --controllers: the names; throws InputError on an empty one.
std::vector<std::string> controller_list(const std::string& text);

nlohmann::json vector_json(const Eigen::VectorXd& v);
nlohmann::json points_json(const LegPoints& points);
// A matrix as a list of rows.
nlohmann::json matrix_json(const Eigen::MatrixXd& m);

// Parses `args` with `options` (positional ones optional); prints help and returns true when
// --help was given. Throws InputError on unknown options or bad values.
bool parse_options(
    const std::string& command, const std::string& summary,
    const boost::program_options::options_description& options,
    const std::vector<std::string>& args, boost::program_options::variables_map& vm,
    const boost::program_options::positional_options_description* positional = nullptr);

// Runs `body`, turning exceptions into a message on stderr and an exit code.
int run_guarded(const std::string& command, const std::function<int()>& body);

}  // namespace stewartlab::cli
