// The sensitivity report of a model's natural frequencies (issue 14), as a structural engineer
// reads it: one self-contained HTML page (inline SVG, nothing fetched), and the same tables as
// JSON and CSV. Built on ad/network_sensitivity.hpp: per mode and parameter the exact
// derivative, the elasticity (p / f) df/dp, its rank (tornado chart), the finite difference
// of re-solved frequencies beside it (step and agreement); a heat map of elasticities over
// modes and parameters; the MAC between the modes; a drawing of each mode shape (an oblique
// projection of the network, undeformed and deformed); the effective modal masses; the Fisher
// information of a frequency test (rank, condition, posterior relative standard deviations,
// correlations); with measured modes, the test correlation: each measured mode paired with the
// model mode of largest MAC, the frequency errors beside the changes of the most influential
// parameters that would close them alone (error / elasticity), COMAC per sensor and the
// cross-orthogonality with the model's mass condensed to the sensors.
//
// Used by `holzer sensitivity` (studies/driver.cpp) and the study sensitivity_report.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "ad/network_response_gradients.hpp"
#include "ad/network_sensitivity.hpp"
#include "core/io/loaded_model.hpp"
#include "core/io/measured_modes.hpp"
#include "core/network/damped_network.hpp"
#include "core/network/mode_correlation.hpp"

namespace holzer {

struct SensitivityReportOptions {
  std::vector<std::string> wrt;    ///< glob patterns (empty: every parameter)
  FrequencyRequest request;        ///< which roots
  SensitivityOptions sensitivity;  ///< its shape_points with shape_labels (MEMBER@S)
  std::vector<std::string> shape_labels;
  std::string source;  ///< the model file's path ("" for a built-in model)
  /// Measured modes for test correlation (ReadMeasuredModesCsv); none: no correlation.
  std::optional<MeasuredModes> test;
  /// A second model's network (e.g. the model after estimation) whose modes are compared with
  /// these by the MAC (MacVector) at the nodes both have (by name); none: no comparison.
  std::optional<Network<double>> compare;
  /// Static deflections studied too: node loads (global axes) and the outputs NODE.DOF (with
  /// their labels); none when outputs is empty.
  std::vector<NodeLoad> static_loads;
  std::vector<NodeDof> deflections;
  std::vector<std::string> deflection_labels;
  /// Transfer-function peaks of these channels (their points among sensitivity.shape_points),
  /// with their labels, at modal damping ratio transfer_zeta (ModalTransferPeaks).
  std::vector<TransferChannel> transfers;
  std::vector<std::string> transfer_labels;
  double transfer_zeta = 0.01;
};

struct SensitivityReport {
  std::string model, units, source;
  std::vector<std::string> shape_labels;  ///< of SensitivityOptions::shape_points
  Network<double> network;                ///< the network solved (for the drawings)
  FrequencySensitivities s;
  FrequencyIdentifiability identifiability;
  /// Largest fd_agreement over the entries compared, and how many were compared.
  double worst_agreement = 0.0;
  int compared = 0;
  /// Per mode, its participation factors Gamma and effective masses Gamma^2 in the six rigid
  /// motions (x, y, z translations, rotations about the global axes through the origin:
  /// NetworkParticipationFactors), and those motions' masses (NetworkRigidMasses); empty when the
  /// network has appendages.
  std::vector<Eigen::Matrix<double, 6, 1>> participation, effective_mass;
  Eigen::Matrix<double, 6, 1> rigid_mass = Eigen::Matrix<double, 6, 1>::Zero();
  std::string effective_mass_note;  ///< why there are none, if so
  /// Test correlation, when a test was given: the measured modes, their correlation with the
  /// model's (core/network/mode_correlation.hpp).
  bool has_test = false;
  MeasuredModes test;
  ModeCorrelation correlation;
  /// The second model, when given: its name, modes (the same request) and the MAC of these
  /// modes (rows) against its modes (columns) at the common nodes' translations.
  std::string compare_model;
  NetworkModes compare_modes;
  Eigen::MatrixXd compare_mac;
  int common_nodes = 0;
  /// The static deflections, when asked: values and exact derivatives
  /// (NetworkResponseDerivatives at omega = 0), five-point differences of re-solved responses
  /// (outputs x parameters, the frequencies' steps; NaN where not computed), and labels.
  NetworkResponseGradients statics;
  Eigen::MatrixXd fd_statics;
  std::vector<std::string> deflection_labels;
  /// The transfer-function peaks, when channels were given, and their labels.
  TransferPeaks transfers;
  std::vector<std::string> transfer_labels;
  /// A damped model (FirstDamping): what damps it; the sections above are its undamped
  /// counterpart's (WithoutDamping), and its complex roots up to the highest frequency
  /// reported (DampedNetworkRoots, DefaultDampedRegion) with d zeta / dp per parameter (NaN
  /// for repeated and defective roots) are here.
  std::string damping;
  DampedRoots damped;
  Eigen::MatrixXd d_zeta;  ///< roots x parameters
};

/// The study sensitivity_report's options on the 3-D Mini-MAST network `net`
/// (MiniMastNetwork()): every mode below fmax_hz, every parameter, frequencies known to sigma,
/// and the tip's driving-point receptances in bending (ux: its modes come in repeated pairs,
/// shown as group residues) and torsion (rz: simple modes, with their derivatives).
SensitivityReportOptions MiniMastReportOptions(const Network<double>& net, double fmax_hz = 100.0,
                                               double sigma = 0.01);

/// The report of `model` (a file's LoadedModel: its parameters, seeding and re-solves). Throws
/// std::invalid_argument on a pattern that matches nothing or a bad option.
SensitivityReport BuildSensitivityReport(const LoadedModel& model,
                                         const SensitivityReportOptions& options);

void WriteSensitivityJson(const SensitivityReport& report, std::ostream& out);
/// One row per mode and parameter: mode,hz,kind,multiplicity,directional,parameter,value,
/// d_hz,elasticity,rank,fd_d_hz,fd_step,agreement (empty cells where not defined).
void WriteSensitivityCsv(const SensitivityReport& report, std::ostream& out);
/// A terminal summary: per mode its frequency and its five largest elasticities.
void WriteSensitivityTable(const SensitivityReport& report, std::ostream& out);
void WriteSensitivityHtml(const SensitivityReport& report, std::ostream& out);

/// One row per channel, mode it sees and parameter: channel,mode,hz,residue,peak,peak_hz,
/// generalised_mass,parameter,d_residue,fd_d_residue,peak_elasticity,d_generalised_mass.
void WriteTransferCsv(const SensitivityReport& report, std::ostream& out);

/// Writes report.html, report.json, report.csv (transfers.csv with channels), network.vtk
/// and mode_NN.vtk per mode
/// (studies/network_vtk.hpp) into directory dir (created if needed); throws
/// std::runtime_error naming the file that cannot be written.
void WriteSensitivityFiles(const SensitivityReport& report, const std::string& dir);

}  // namespace holzer
