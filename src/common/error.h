// Errors of the user's input: a file, a field, a rule, and (where known) a line.
#pragma once

#include <stdexcept>
#include <string>

namespace swarmsim {

// Thrown for bad input (scene file, paths file, command line). The CLI prints what() on one line
// and exits with code 2.
class InputError : public std::runtime_error {
 public:
  // file: the file (or "command line"); field: the dotted field name; rule: what was violated;
  // line: 1-based source line, 0 when unknown.
  InputError(const std::string& file, const std::string& field, const std::string& rule,
             int line = 0)
      : std::runtime_error(format(file, field, rule, line)),
        file_(file), field_(field), rule_(rule), line_(line) {}

  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& rule() const { return rule_; }
  int line() const { return line_; }

 private:
  static std::string format(const std::string& file, const std::string& field,
                            const std::string& rule, int line) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    s += ": ";
    if (!field.empty()) s += "field '" + field + "': ";
    s += rule;
    return s;
  }
  std::string file_, field_, rule_;
  int line_;
};

// Thrown when an output cannot be written part-way through a run (a full disk, an unwritable
// directory), after everything finished before it is safely kept: what() says what was kept and
// how to go on. The CLI prints it on one line and exits with code 6.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace swarmsim
