// The general driver: holzer SUBCOMMAND MODEL.yaml [options] (DESIGN.md, "Interfaces").
//
//   holzer modes MODEL [--count N | --fmax HZ] [--set NAME=VALUE]... [--wrt NAME[,NAME...]]
//                [--format table|json|csv]
//       natural frequencies in Hz with rad/s beside them (the first 10 without --count or
//       --fmax), each repeated root listed once per multiplicity; with --wrt the exact
//       derivatives d Hz / d p (per unit of p, in the file's units) of every simple root.
//   holzer response MODEL [--force NAME@X=F]... [--moment NAME@X=C]... [--q MEMBER=Q]...
//                --at NAME@X... [--omega RAD_S] [--format table|json|csv]
//       static or harmonic w, theta, M, V and foundation pressure; NAME@X is a member and x
//       from its `from` end, or a tail and s >= 0 from its node. Above a tail's cut-off
//       sqrt(k / m) the response radiates and is complex: each quantity is printed as
//       amplitude and phase (q(t) = |q| cos(omega t + arg q), keys q_amplitude, q_phase_rad).
//   holzer influence MODEL --at MEMBER@X [--quantity w|theta|M|V] [--along MEMBER]...
//                [--points N] [--omega RAD_S] [--format table|json|csv]
//       influence line: the quantity at the point for a unit force (+w) at N + 1 equally spaced
//       positions along each member of --along (default all), static or harmonic.
//   holzer params MODEL [--set NAME=VALUE]... [--format table|json|csv]
//       every parameter NAME.PROPERTY with its value.
//   holzer estimate ESTIMATION [--solver lm|ipopt|nlopt] [--starts N] [--format table|json]
//       Bayesian updating of a network model from measured frequencies and static
//       displacements (studies/estimate_command.hpp; file schema in optim/estimation_file.hpp).
//   holzer sensitivity MODEL [--wrt PATTERN[,PATTERN...]] [--count N | --fmax HZ] [--sigma S]
//                [--fd-step H] [--no-fd] [--format table|json|csv|html] [--output DIR]
//       exact sensitivities of the natural frequencies, elasticities, finite-difference
//       checks, MAC and identifiability (studies/sensitivity_report.hpp).
//
// --set values are numbers or arithmetic as in model files ("2*27565000"). The program never
// converts units: the file's declared units are reported as given.
//
// Exit status: 0 success (and --help), 2 bad input (command line, model file, unknown parameter,
// non-numeric or out-of-range value), 1 when the computation reports a non-success status.
// Results go to out; messages (one paragraph) to err. No exception escapes.
#pragma once

#include <ostream>

namespace holzer {

/// Runs the driver on the command line argv[0..argc) (argv[0] is the program name).
int RunHolzer(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace holzer
