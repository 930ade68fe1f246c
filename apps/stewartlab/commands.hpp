#pragma once
// The subcommands of `stewartlab`; each takes its own arguments (after the subcommand name)
// and returns the process exit code.
#include <string>
#include <vector>

namespace stewartlab::cli {

int export_command(const std::vector<std::string>& args);
int info_command(const std::vector<std::string>& args);
int laws_command(const std::vector<std::string>& args);
int merge_command(const std::vector<std::string>& args);
int model_command(const std::vector<std::string>& args);
int search_command(const std::vector<std::string>& args);
int simulate_command(const std::vector<std::string>& args);
int study_command(const std::vector<std::string>& args);

}  // namespace stewartlab::cli
