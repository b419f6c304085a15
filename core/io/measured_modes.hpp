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
#include <map>
#include <string>
#include <vector>

#include "core/network/network.hpp"

namespace holzer {

struct MeasuredModes {
  std::string source;
  std::vector<std::string> sensors;  ///< NODE.DOF
  std::vector<double> hz;            ///< per measured mode
  Eigen::MatrixXd shapes;            ///< sensors x modes
  /// Per measured mode its viscous damping ratio where the test gives one, else NaN (empty:
  /// none given).
  std::vector<double> damping;
  /// Test node -> its coordinates (a Universal File's datasets 15 / 2411; empty for a CSV).
  std::map<std::string, Eigen::Vector3d> node_positions;
  /// What reading and matching did that a reader should know (skipped datasets, the
  /// reference used, each test node's model node and distance).
  std::vector<std::string> notes;
};

/// Parses CSV text (source names it in errors). Throws ModelFileError (core/io/model_file.hpp)
/// with the line, column and what was expected.
MeasuredModes ParseMeasuredModesCsv(const std::string& text, const std::string& source);
/// Reads the CSV file at path; an unreadable file is a ModelFileError too.
MeasuredModes ReadMeasuredModesCsv(const std::string& path);

/// Renames the sensors' test nodes to the model's nodes: with node_positions, each test node
/// to the model node nearest to it (within 1 % of the network's extent, no two test nodes on
/// one model node; the largest distance is noted); without, by name. Throws
/// std::invalid_argument naming the test node that matches none.
void MatchTestNodes(const Network<double>& net, MeasuredModes* test);

}  // namespace holzer
