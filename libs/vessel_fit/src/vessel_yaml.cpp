#include "helmsman/vessel_fit/vessel_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <sstream>
#include <stdexcept>

#include "helmsman/runfolder/format.hpp"

namespace helmsman::vessel_fit {
namespace {

// Nine significant digits, as the run folder's batch writer writes numbers (yaml-cpp turns a
// double into its shortest exact text when it is assigned, before any emitter setting).
std::string number(double v) {
  return runfolder::format_number(v, runfolder::NumberStyle::kSignificant9);
}

YAML::Node mapping(YAML::Node parent, const char* key) {
  YAML::Node n = parent[key];
  if (!n.IsMap()) throw std::runtime_error(std::string("vessel file has no mapping '") + key + "'");
  return n;
}

void put_hull(YAML::Node root, const vessel::HullParams& h) {
  YAML::Node d = mapping(root, "damping");
  d["d11_ns_per_m"] = number(h.damping.d11_ns_per_m);
  d["d22_ns_per_m"] = number(h.damping.d22_ns_per_m);
  d["d66_nms"] = number(h.damping.d66_nms);
  d["quadratic"]["n_rr_nms2"] = number(h.damping.n_rr_nms2);
  YAML::Node a = mapping(root, "added_mass");
  a["x_udot_kg"] = number(h.added_mass.x_udot_kg);
  a["y_vdot_kg"] = number(h.added_mass.y_vdot_kg);
  a["n_rdot_kgm2"] = number(h.added_mass.n_rdot_kgm2);
}

void put_thrusters(YAML::Node root, const vessel::VesselParams& p) {
  YAML::Node list = root["azimuths"];
  if (!list.IsSequence() || list.size() != p.azimuths.size()) {
    throw std::runtime_error("vessel file's azimuths differ from the fitted vessel's");
  }
  for (std::size_t i = 0; i < p.azimuths.size(); ++i) {
    list[i]["thrust_coefficient_ns2"] = number(p.azimuths[i].thrust_coefficient_ns2);
  }
  if (p.bow_thruster.present) {
    mapping(root, "bow_thruster")["thrust_per_pwm_n"] = number(p.bow_thruster.thrust_per_pwm_n);
  }
}

}  // namespace

std::string fitted_vessel_yaml(const std::string& start_yaml, const vessel::VesselParams& fitted,
                               const std::string& header_comment) {
  YAML::Node root = YAML::Load(start_yaml);
  if (!root.IsMap()) throw std::runtime_error("vessel file is not a YAML mapping");
  put_hull(root, fitted.hull);
  put_thrusters(root, fitted);
  YAML::Emitter out;
  out << root;
  std::ostringstream text;
  std::istringstream comment(header_comment);
  for (std::string line; std::getline(comment, line);) text << "# " << line << "\n";
  text << out.c_str() << "\n";
  return text.str();
}

}  // namespace helmsman::vessel_fit
