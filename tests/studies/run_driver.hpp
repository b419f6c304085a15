// Running the holzer driver in-process from the tests of tests/studies: the shipped model files
// and RunHolzer on an argument list, with what it printed.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "studies/driver.hpp"

namespace holzer {
namespace test {

/// A file of studies/models (HOLZER_MODELS_DIR is set by the test's CMake target).
inline std::string ModelPath(const std::string& file) {
  return std::string(HOLZER_MODELS_DIR) + "/" + file;
}

/// A model file written to the temporary directory for one test, removed afterwards.
class TemporaryModel {
 public:
  TemporaryModel(const std::string& file, const std::string& text)
      : path_((std::filesystem::temp_directory_path() /
               ("holzer_test_" + std::to_string(::getpid()) + "_" + file))
                  .string()) {
    std::ofstream(path_) << text;
  }
  ~TemporaryModel() { std::filesystem::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Exit code and the text printed on stdout and stderr.
struct RunResult {
  int code = -1;
  std::string out, err;
};

/// RunHolzer on the arguments after the program name.
inline RunResult RunDriver(std::vector<std::string> args) {
  args.insert(args.begin(), "holzer");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  RunResult r;
  r.code = RunHolzer(static_cast<int>(argv.size()), argv.data(), out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

/// RunDriver with --format json: the JSON it printed, expecting exit 0 and nothing on stderr.
inline nlohmann::json RunJson(std::vector<std::string> args) {
  args.push_back("--format");
  args.push_back("json");
  const RunResult r = RunDriver(args);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  if (r.code != 0) return nlohmann::json::object();
  return nlohmann::json::parse(r.out);
}

}  // namespace test
}  // namespace holzer
