// sensitivity_report: the sensitivity report of the 3-D Mini-MAST a-priori model (seed 001's
// PDEMOD model, studies/models/minimast.yaml built in): every mode below 100 Hz, every
// parameter, the tip's driving-point receptances in bending (x) and torsion (rz), written as
// report.html, report.json, report.csv, transfers.csv and VTK files into --output (default
// sensitivity_report/); runs with no arguments.
#include <fmt/format.h>

#include <iostream>
#include <stdexcept>

#include "core/io/universal_file.hpp"
#include "core/network/reference_networks.hpp"
#include "studies/command_line.hpp"
#include "studies/sensitivity_report.hpp"

int main(int argc, char** argv) {
  using namespace holzer;
  CommandLine app{
      "sensitivity_report: exact sensitivities of the 3-D Mini-MAST a-priori model's natural "
      "frequencies (HTML, JSON, CSV)"};
  std::string output = "sensitivity_report";
  double fmax = 100.0, sigma = 0.01;
  app.Add("--output", output, "directory for report.html, report.json, report.csv");
  app.Add("--fmax", fmax, "highest frequency (Hz)").Positive();
  app.Add("--sigma", sigma, "frequency measurement standard deviation, relative (seed 001: 1 %)")
      .Positive();
  std::string test;
  app.Add("--test", test,
          "measured modes to correlate (CSV hz,NODE.DOF,... of core/io/measured_modes.hpp or a "
          "Universal File of core/io/universal_file.hpp)");
  if (const int code = app.Parse(argc, argv, std::cout, std::cerr); code >= 0) return code;
  try {
    const Network<double> net = MiniMastNetwork();
    SensitivityReportOptions options = MiniMastReportOptions(net, fmax, sigma);
    if (!test.empty()) options.test = ReadMeasuredModes(test);
    const SensitivityReport report = BuildSensitivityReport(LoadedModel(net), options);
    WriteSensitivityFiles(report, output);
    WriteSensitivityTable(report, std::cout);
    std::cout << fmt::format(
        "written: {0}/report.html, report.json, report.csv, transfers.csv, network.vtk, "
        "mode_NN.vtk\n",
        output);
    return report.s.modes.status == ComputationStatus::kSuccess ? 0 : 1;
  } catch (const std::invalid_argument& e) {
    std::cerr << "sensitivity_report: " << e.what() << "\n";
    return 2;
  } catch (const std::runtime_error& e) {
    std::cerr << "sensitivity_report: " << e.what() << "\n";
    return 1;
  }
}
