// A small command-line reader: positional arguments and --flag [value] options, each checked
// against the command's list; every misuse an InputError naming the flag.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/vec3.h"

namespace swarmsim {

struct OptionSpec {
  std::string name;   // "--seed"
  bool takes_value;   // false for switches such as "--strict"
  std::string help;   // One line for usage text.
};

class Args {
 public:
  // Reads argv[first..argc). Throws InputError on unknown options, missing values and an
  // option given twice.
  Args(int argc, char** argv, int first, const std::vector<OptionSpec>& specs);

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::string get(const std::string& name, const std::string& fallback) const;
  long long get_int(const std::string& name, long long fallback, long long lo, long long hi) const;
  std::uint64_t get_seed(const std::string& name, std::uint64_t fallback) const;
  double get_double(const std::string& name, double fallback, double lo, double hi) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
};

// "X,Y,Z" given to option `name`: three numbers, each in [lo, hi]. Throws InputError naming the
// option and `what` ("three finite numbers up to 1e9 (m)").
Vec3 parse_vec3_option(const std::string& name, const std::string& text, double lo, double hi,
                       const std::string& what);

// Usage text of a command.
std::string usage(const std::string& synopsis, const std::vector<OptionSpec>& specs);

}  // namespace swarmsim
