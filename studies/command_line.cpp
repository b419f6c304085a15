#include "studies/command_line.hpp"

#include <CLI/CLI.hpp>
#include <ostream>

namespace holzer {

CommandLine::Option& CommandLine::Option::Positive() {
  option_->check(CLI::PositiveNumber);
  return *this;
}

CommandLine::Option& CommandLine::Option::InRange(int lo, int hi) {
  option_->check(CLI::Range(lo, hi));
  return *this;
}

CommandLine::Option& CommandLine::Option::InRange(double lo, double hi) {
  option_->check(CLI::Range(lo, hi));
  return *this;
}

CommandLine::Option& CommandLine::Option::OneOf(const std::vector<std::string>& set) {
  option_->check(CLI::IsMember(set));
  return *this;
}

CommandLine::Option& CommandLine::Option::Delimiter(char c) {
  option_->delimiter(c);
  return *this;
}

CommandLine::CommandLine(const std::string& description)
    : app_(std::make_unique<CLI::App>(description)) {}

CommandLine::~CommandLine() = default;

CommandLine::Option CommandLine::Add(const std::string& name, std::string& value,
                                     const std::string& help) {
  return Option(app_->add_option(name, value, help));
}

CommandLine::Option CommandLine::Add(const std::string& name, double& value,
                                     const std::string& help) {
  return Option(app_->add_option(name, value, help));
}

CommandLine::Option CommandLine::Add(const std::string& name, int& value, const std::string& help) {
  return Option(app_->add_option(name, value, help));
}

CommandLine::Option CommandLine::Add(const std::string& name, unsigned& value,
                                     const std::string& help) {
  return Option(app_->add_option(name, value, help));
}

CommandLine::Option CommandLine::Add(const std::string& name, std::vector<double>& value,
                                     const std::string& help) {
  return Option(app_->add_option(name, value, help));
}

void CommandLine::AddFlag(const std::string& name, bool& value, const std::string& help) {
  app_->add_flag(name, value, help);
}

void CommandLine::AddFormat(std::string& format) {
  Add("--format", format, "table or json").OneOf({"table", "json"});
}

int CommandLine::Parse(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  try {
    app_->parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app_->exit(e, out, err) == 0 ? 0 : 2;
  }
  return -1;
}

}  // namespace holzer
