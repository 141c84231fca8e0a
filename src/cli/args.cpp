#include "cli/args.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "common/error.h"
#include "common/numbering.h"

namespace swarmsim {
namespace {
const char* kCli = "command line";
}

Args::Args(int argc, char** argv, int first, const std::vector<OptionSpec>& specs) {
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "-h") a = "--help";  // Every command's short help.
    if (a.size() < 2 || a.rfind("--", 0) != 0) {
      if (!a.empty() && a[0] == '-' && a.size() > 1)
        throw InputError(kCli, a, "unknown option (options are spelled --name)");
      positional_.push_back(a);
      continue;
    }
    std::string value;
    bool inline_value = false;
    if (const auto eq = a.find('='); eq != std::string::npos)
      value = a.substr(eq + 1), a = a.substr(0, eq), inline_value = true;
    const OptionSpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.name == a) spec = &s;
    if (!spec) {
      std::string known;
      for (const auto& s : specs) known += (known.empty() ? "" : ", ") + s.name;
      throw InputError(kCli, a, "unknown option (known: " + known + ")");
    }
    if (spec->takes_value && !inline_value) {
      if (i + 1 >= argc || std::string(argv[i + 1]).rfind("--", 0) == 0)
        throw InputError(kCli, a, "needs a value");
      value = argv[++i];
    } else if (!spec->takes_value && inline_value) {
      throw InputError(kCli, a, "takes no value");
    }
    if (values_.count(a))
      throw InputError(kCli, a, "given twice (each option once)");
    values_[a] = value;
  }
}

std::string Args::get(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

long long Args::get_int(const std::string& name, long long fallback, long long lo,
                        long long hi) const {
  if (!has(name)) return fallback;
  const std::string s = get(name, "");
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || errno == ERANGE)
    throw InputError(kCli, name, "must be an integer, got '" + s + "'");
  if (v < lo || v > hi)
    throw InputError(kCli, name, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                     "], got " + s);
  return v;
}

std::uint64_t Args::get_seed(const std::string& name, std::uint64_t fallback) const {
  if (!has(name)) return fallback;
  const std::string s = get(name, "");
  const std::optional<std::uint64_t> v = parse_seed_text(s);
  if (!v)
    throw InputError(kCli, name,
                     "must be a seed: 0 to 18446744073709551615, in decimal or as 0x and hex "
                     "digits (as the outputs write it), got '" + s + "'");
  return *v;
}

double Args::get_double(const std::string& name, double fallback, double lo, double hi) const {
  if (!has(name)) return fallback;
  const std::string s = get(name, "");
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v))
    throw InputError(kCli, name, "must be a finite number, got '" + s + "'");
  if (v < lo || v > hi)
    throw InputError(kCli, name, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                     "], got " + s);
  return v;
}

std::string usage(const std::string& synopsis, const std::vector<OptionSpec>& specs) {
  std::string u = "usage: " + synopsis + "\n";
  for (const auto& s : specs) {
    std::string left = "  " + s.name + (s.takes_value ? " VALUE" : "");
    if (left.size() < 24) left.resize(24, ' ');
    u += left + " " + s.help + "\n";
  }
  return u;
}

Vec3 parse_vec3_option(const std::string& name, const std::string& text, double lo, double hi,
                       const std::string& what) {
  Vec3 v;
  std::size_t pos = 0;
  for (int a = 0; a < 3; ++a) {
    const std::size_t end = a < 2 ? text.find(',', pos) : text.size();
    const std::string part = end == std::string::npos ? "" : text.substr(pos, end - pos);
    char* stop = nullptr;
    const double x = std::strtod(part.c_str(), &stop);
    if (part.empty() || *stop != '\0' || !std::isfinite(x) || x < lo || x > hi)
      throw InputError("command line", name, "must be X,Y,Z: " + what + ", got '" + text + "'");
    (a == 0 ? v.x : a == 1 ? v.y : v.z) = x;
    pos = end + 1;
  }
  return v;
}

}  // namespace swarmsim
