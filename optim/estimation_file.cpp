#include "optim/estimation_file.hpp"

#include <cmath>
#include <filesystem>
#include <map>

#include "core/io/network_file.hpp"
#include "core/io/yaml_reader.hpp"

namespace holzer::optim {

namespace {

using namespace io_detail;  // NOLINT: the shared YAML reading helpers

/// sigma or rel_sigma * |prior| (exactly one given, > 0).
double Sigma(const Source& source, const MapView& item, double reference) {
  const bool absolute = item.Has("sigma"), relative = item.Has("rel_sigma");
  if (absolute == relative)
    source.Fail(item.where(), std::string("expected exactly one of 'sigma' and 'rel_sigma', got ") +
                                  (absolute ? "both" : "neither"));
  const std::string key = absolute ? "sigma" : "rel_sigma";
  const double value = item.Number(key);
  const double sigma = absolute ? value : value * std::abs(reference);
  if (!(value > 0.0) || !(sigma > 0.0))
    source.Fail(item.ValueWhere(key), "expected a standard deviation > 0, got " +
                                          Describe(item.Get(key)) +
                                          (absolute ? "" : " (of a zero reference value)"));
  return sigma;
}

int NodeIndex(const Source& source, const MapView& item, const std::string& key,
              const Network<double>& net) {
  const std::string name = item.String(key, "a node name");
  if (const int i = net.FindNode(name); i >= 0) return i;
  std::vector<std::string> names;
  for (const auto& n : net.nodes) names.push_back(n.name);
  source.Fail(item.ValueWhere(key),
              "expected a node of the model (" + JoinNames(names) + "), got '" + name + "'");
}

/// The DOF named under "dof": 0..5 for ux, uy, uz, rx, ry, rz.
int Dof(const Source& source, const MapView& item) {
  const std::string dof = item.String("dof", "ux, uy, uz, rx, ry or rz");
  if (const int k = NodeDofIndex(dof); k >= 0) return k;
  source.Fail(item.ValueWhere("dof"), "expected ux, uy, uz, rx, ry or rz, got '" + dof + "'");
}

void ReadUnknowns(const Source& source, const MapView& top, NetworkEstimationData* d) {
  const std::vector<YAML::Node> items = ListOf(source, top, "unknowns", "unknowns");
  if (items.empty()) source.Fail(top.ValueWhere("unknowns"), "expected at least one unknown");
  const Where list = top.ValueWhere("unknowns");
  std::map<std::string, int> index;
  std::vector<MapView> views;
  for (size_t i = 0; i < items.size(); ++i) {
    views.emplace_back(source, items[i], ItemWhere(list, items[i], i, "unknowns"),
                       "an unknown (name, prior, sigma or rel_sigma, sets)");
    const MapView& item = views.back();
    item.CheckKeys({"name", "prior", "sigma", "rel_sigma", "lower", "upper", "sets"},
                   "in an unknown");
    EstimatedParameter p;
    p.name = item.String("name", "an unknown's name");
    if (!index.emplace(p.name, static_cast<int>(i)).second)
      source.Fail(item.ValueWhere("name"),
                  "expected unique unknown names, got '" + p.name + "' twice");
    p.prior = item.Number("prior");
    p.sigma = Sigma(source, item, p.prior);
    if (item.Has("lower")) p.lower = item.Number("lower");
    if (item.Has("upper")) p.upper = item.Number("upper");
    if (!(p.lower <= p.prior && p.prior <= p.upper))
      source.Fail(item.ValueWhere("prior"), "expected the prior inside [lower, upper]");
    d->parameters.push_back(p);
  }
  // Targets second: powers may name unknowns listed later.
  const std::vector<std::string> known = d->base.ParameterNames();
  for (size_t i = 0; i < views.size(); ++i) {
    const MapView& item = views[i];
    const std::vector<YAML::Node> sets = ListOf(source, item, "sets", "network parameters");
    if (sets.empty())
      source.Fail(item.ValueWhere("sets"), "expected at least one network parameter to set");
    const Where where = item.ValueWhere("sets");
    for (size_t k = 0; k < sets.size(); ++k) {
      const Where at = ItemWhere(where, sets[k], k, where.key);
      ParameterMap m;
      if (sets[k].IsScalar()) {
        m.target = sets[k].Scalar();
        m.factors = {{static_cast<int>(i), 1.0}};
      } else {
        const MapView target(source, sets[k], at,
                             "a network parameter name or {parameter, coefficient, powers}");
        target.CheckKeys({"parameter", "coefficient", "powers"}, "in a target of an unknown");
        m.target = target.String("parameter", "a network parameter NAME.PROPERTY");
        if (target.Has("coefficient")) m.coefficient = target.Number("coefficient");
        if (!target.Has("powers")) {
          m.factors = {{static_cast<int>(i), 1.0}};
        } else {
          const MapView powers(source, target.Get("powers"), target.ValueWhere("powers"),
                               "a mapping of unknown names to powers");
          std::vector<std::string> names;
          for (const EstimatedParameter& p : d->parameters) names.push_back(p.name);
          powers.CheckKeys(names, "(the unknowns) in powers");
          for (const std::string& name : names)
            if (powers.Has(name)) m.factors.push_back({index.at(name), powers.Number(name)});
        }
      }
      bool found = false;
      for (const std::string& name : known) found = found || name == m.target;
      if (!found)
        source.Fail(at, "expected a parameter of the model (e.g. " + JoinNames(known, 12) +
                            "), got '" + m.target + "'");
      d->map.push_back(m);
    }
  }
}

void ReadFrequencies(const Source& source, const MapView& top, NetworkEstimationData* d) {
  if (!top.Has("frequencies")) return;
  const std::vector<YAML::Node> items = ListOf(source, top, "frequencies", "measured modes");
  const Where list = top.ValueWhere("frequencies");
  for (size_t i = 0; i < items.size(); ++i) {
    const MapView item(source, items[i], ItemWhere(list, items[i], i, "frequencies"),
                       "a measured mode (mode, order, hz, sigma or rel_sigma)");
    item.CheckKeys({"mode", "order", "hz", "sigma", "rel_sigma", "shape"}, "in a measured mode");
    FrequencyObservation f;
    const std::string mode = item.String("mode", "bending, torsion or axial");
    if (mode == "bending") {
      f.family = ModeFamily::kBending;
    } else if (mode == "torsion") {
      f.family = ModeFamily::kTorsion;
    } else if (mode == "axial") {
      f.family = ModeFamily::kAxial;
    } else {
      source.Fail(item.ValueWhere("mode"),
                  "expected bending, torsion or axial, got '" + mode + "'");
    }
    const double order = item.Number("order");
    if (!(order >= 1.0) || order != std::floor(order) || order > 1e6)
      source.Fail(item.ValueWhere("order"),
                  "expected an integer order >= 1, got " + Describe(item.Get("order")));
    f.order = static_cast<int>(order);
    f.hz = item.Number("hz");
    if (!(f.hz > 0.0))
      source.Fail(item.ValueWhere("hz"),
                  "expected a frequency > 0 [Hz], got " + Describe(item.Get("hz")));
    f.sigma = Sigma(source, item, f.hz);
    if (item.Has("shape")) {
      const std::vector<YAML::Node> parts = ListOf(source, item, "shape", "shape components");
      const Where where = item.ValueWhere("shape");
      for (size_t k = 0; k < parts.size(); ++k) {
        const MapView c(source, parts[k], ItemWhere(where, parts[k], k, where.key),
                        "a shape component {at, dof, value}");
        c.CheckKeys({"at", "dof", "value"}, "in a shape component");
        f.shape.push_back({NodeIndex(source, c, "at", d->base), Dof(source, c), c.Number("value")});
      }
    }
    d->frequencies.push_back(f);
  }
}

void ReadStatics(const Source& source, const MapView& top, NetworkEstimationData* d) {
  if (!top.Has("statics")) return;
  const std::vector<YAML::Node> items = ListOf(source, top, "statics", "static measurements");
  const Where list = top.ValueWhere("statics");
  for (size_t i = 0; i < items.size(); ++i) {
    const MapView item(source, items[i], ItemWhere(list, items[i], i, "statics"),
                       "a static measurement (name, loads, at, dof, measured, sigma)");
    item.CheckKeys({"name", "loads", "at", "dof", "measured", "sigma", "rel_sigma"},
                   "in a static measurement");
    StaticObservation s;
    s.label = item.Has("name") ? item.String("name", "a label") : "static " + std::to_string(i);
    const std::vector<YAML::Node> loads = ListOf(source, item, "loads", "loads");
    if (loads.empty()) source.Fail(item.ValueWhere("loads"), "expected at least one load");
    const Where where = item.ValueWhere("loads");
    for (size_t k = 0; k < loads.size(); ++k) {
      const MapView load(source, loads[k], ItemWhere(where, loads[k], k, where.key),
                         "a load {at, force, moment}");
      load.CheckKeys({"at", "force", "moment"}, "in a load");
      NodeLoad l;
      l.node = NodeIndex(source, load, "at", d->base);
      if (load.Has("force")) l.load.head<3>() = Vector(source, load, "force");
      if (load.Has("moment")) l.load.tail<3>() = Vector(source, load, "moment");
      s.loads.push_back(l);
    }
    s.node = NodeIndex(source, item, "at", d->base);
    s.dof = Dof(source, item);
    s.measured = item.Number("measured");
    s.sigma = Sigma(source, item, s.measured);
    d->statics.push_back(s);
  }
}

}  // namespace

NetworkEstimationData ParseEstimation(const std::string& yaml_text, const std::string& source_name,
                                      const std::string& base_directory) {
  const Source source(source_name);
  const YAML::Node doc = LoadYaml(source, yaml_text);
  const MapView top(source, doc, Where{}, "a mapping of estimation keys");
  top.CheckKeys({"holzer", "kind", "model", "priors_in_cost", "unknowns", "frequencies", "statics"},
                "at the top of an estimation file");
  CheckVersionAndKind(source, top, "estimation");
  NetworkEstimationData d;
  const std::filesystem::path model = top.String("model", "a network model file");
  d.base = LoadNetworkFile(
      (model.is_absolute() ? model : std::filesystem::path(base_directory) / model).string());
  if (top.Has("priors_in_cost")) {
    const std::string v = top.String("priors_in_cost", "true or false");
    if (v != "true" && v != "false")
      source.Fail(top.ValueWhere("priors_in_cost"), "expected true or false, got '" + v + "'");
    d.priors_in_cost = v == "true";
  }
  ReadUnknowns(source, top, &d);
  ReadFrequencies(source, top, &d);
  ReadStatics(source, top, &d);
  if (d.frequencies.empty() && d.statics.empty())
    source.Fail(top.where(), "expected at least one measurement (frequencies or statics)");
  return d;
}

NetworkEstimationData LoadEstimationFile(const std::string& path) {
  return ParseEstimation(ReadModelText(path), path,
                         std::filesystem::path(path).parent_path().string());
}

}  // namespace holzer::optim
