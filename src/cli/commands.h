// The swarmsim subcommands. Each returns the process exit code: 0 success, 2 bad input,
// others as documented per command; bad input is thrown as InputError and mapped to 2 by main.
#pragma once

#include <string>

namespace swarmsim {

int run_plan(int argc, char** argv);   // swarmsim plan SCENE ...
int run_fly(int argc, char** argv);    // swarmsim fly SCENE ...
int run_bench(int argc, char** argv);  // swarmsim bench SCENE ...
int run_validate(int argc, char** argv);  // swarmsim validate SCENE ...

struct DisturbanceSettings;
// Sets d's turbulence to a named level (none, light, moderate, severe); InputError otherwise.
void apply_turbulence_level(const std::string& level, DisturbanceSettings& d);

}  // namespace swarmsim
