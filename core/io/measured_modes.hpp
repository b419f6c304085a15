// Measured natural frequencies and mode shapes from a test, as CSV: the test-correlation input
// of the sensitivity report (studies/sensitivity_report.hpp).
//
//   # lines starting with # are comments; blank lines are skipped
//   hz,bay18.ux,bay18.uy,bay10.ux
//   0.812,1.0,0.03,0.36
//   0.815,-0.02,1.0,0.01
//
// The header names "hz" first, then the sensors NODE.DOF (DOF one of ux, uy, uz, rx, ry, rz,
// global axes); each row one measured mode: its frequency in Hz (> 0) and its shape at every
// sensor (any scale and sign). Every cell is a finite number.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace holzer {

struct MeasuredModes {
  std::string source;
  std::vector<std::string> sensors;  ///< NODE.DOF
  std::vector<double> hz;            ///< per measured mode
  Eigen::MatrixXd shapes;            ///< sensors x modes
};

/// Parses CSV text (source names it in errors). Throws ModelFileError (core/io/model_file.hpp)
/// with the line, column and what was expected.
MeasuredModes ParseMeasuredModesCsv(const std::string& text, const std::string& source);
/// Reads the CSV file at path; an unreadable file is a ModelFileError too.
MeasuredModes ReadMeasuredModesCsv(const std::string& path);

}  // namespace holzer
