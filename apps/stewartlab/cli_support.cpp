#include "cli_support.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "stewartlab/error.hpp"

namespace po = boost::program_options;

namespace stewartlab::cli {

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

namespace {

// The comma-separated items of an option's value ("a,,b": three, one empty).
std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> items;
  std::string::size_type start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    items.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

}  // namespace

Vec6 parse_vec6(const std::string& option, const std::string& text) {
  const std::vector<std::string> items = split_commas(text);
  if (items.size() != 6) {
    throw InputError("--" + option + " '" + text + "': expected 6 comma-separated numbers, got " +
                     std::to_string(items.size()));
  }
  Vec6 v;
  for (int i = 0; i < 6; ++i) {
    const std::string& item = items[i];
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(item.c_str(), &end);
    const bool whole = !item.empty() && end == item.c_str() + item.size();
    if (!whole || errno == ERANGE || !std::isfinite(value)) {
      throw InputError("--" + option + " '" + text + "': item " + std::to_string(i + 1) + " '" +
                       item + "' is not a finite number");
    }
    v[i] = value;
  }
  return v;
}

std::string non_empty_option(const po::variables_map& vm, const std::string& name,
                             const std::string& expected) {
  const std::string value = vm[name].as<std::string>();
  if (value.empty()) throw InputError("--" + name + " '': expected " + expected);
  return value;
}

std::vector<std::string> controller_list(const std::string& text) {
  const std::vector<std::string> names = split_commas(text);
  for (const std::string& name : names) {
    if (name.empty()) {
      throw InputError("--controllers '" + text + "': expected names separated by commas (a,b)");
    }
  }
  return names;
}

nlohmann::json vector_json(const Eigen::VectorXd& v) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

nlohmann::json points_json(const LegPoints& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const Vec3& p : points) out.push_back(vector_json(p));
  return out;
}

nlohmann::json matrix_json(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

bool parse_options(const std::string& command, const std::string& summary,
                   const po::options_description& options, const std::vector<std::string>& args,
                   po::variables_map& vm, const po::positional_options_description* positional) {
  po::options_description all(options);
  all.add_options()("help,h", "print this help and exit");
  try {
    po::command_line_parser parser(args);
    parser.options(all);
    if (positional) parser.positional(*positional);
    po::store(parser.run(), vm);
    if (vm.count("help")) {
      std::cout << "usage: stewartlab " << command << "\n" << summary << "\n\n" << all << "\n";
      return true;
    }
    po::notify(vm);
  } catch (const po::error& err) {
    throw InputError(std::string(err.what()) + " (see 'stewartlab " +
                     command.substr(0, command.find(' ')) + " --help')");
  }
  return false;
}

int run_guarded(const std::string& command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& err) {
    std::cerr << "stewartlab " << command << ": error: " << err.what() << "\n";
    return kExitInvalidInput;
  } catch (const KinematicsError& err) {
    std::cerr << "stewartlab " << command << ": error: " << err.what() << "\n";
    return kExitInvalidInput;
  } catch (const std::exception& err) {
    std::cerr << "stewartlab " << command << ": failed: " << err.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace stewartlab::cli
