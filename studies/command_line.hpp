// A study's command line: CLI11 behind a small interface, compiled once in
// studies/command_line.cpp. CLI11 is header-only, and every study unit that used it directly
// compiled about 250 KB of its code again (8-10 s a unit).
#pragma once

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace holzer {

class CommandLine {
 public:
  /// One option, to add checks to (each returns the option, so that checks chain).
  class Option {
   public:
    Option& Positive();                                  ///< values > 0 (CLI::PositiveNumber)
    Option& InRange(int lo, int hi);                     ///< lo <= value <= hi (CLI::Range)
    Option& InRange(double lo, double hi);               ///< lo <= value <= hi (CLI::Range)
    Option& OneOf(const std::vector<std::string>& set);  ///< one of set (CLI::IsMember)
    Option& Delimiter(char c);                           ///< a list split at c

   private:
    friend class CommandLine;
    explicit Option(CLI::Option* option) : option_(option) {}
    CLI::Option* option_;
  };

  explicit CommandLine(const std::string& description);
  ~CommandLine();
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;

  /// An option --name that sets value (its initial value is the default).
  Option Add(const std::string& name, std::string& value, const std::string& help);
  Option Add(const std::string& name, double& value, const std::string& help);
  Option Add(const std::string& name, int& value, const std::string& help);
  Option Add(const std::string& name, unsigned& value, const std::string& help);
  Option Add(const std::string& name, std::vector<double>& value, const std::string& help);
  /// A flag in CLI11's syntax ("--x" sets true, "!--no-x" sets false).
  void AddFlag(const std::string& name, bool& value, const std::string& help);
  /// The studies' --format option: "table" or "json" (format's initial value is the default).
  void AddFormat(std::string& format);

  /// Parses the arguments: -1 when the study goes on, otherwise the exit code to return after
  /// the help (0, on out) or the error (2, on err) has been printed.
  int Parse(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

 private:
  std::unique_ptr<CLI::App> app_;
};

}  // namespace holzer
