// deck_keywords.h - the law's deck keywords, shared by `pair_style
// demcontact` and `fix wall/gran/demcontact` so both read them the same
// way. The values' rules and messages are the core's (host layer).

#ifndef DEMCONTACT_LAMMPS_DECK_KEYWORDS_H
#define DEMCONTACT_LAMMPS_DECK_KEYWORDS_H

#include "error.h"

#include <cmath>
#include <cstdlib>
#include <string>

#include "../cpp/demcontact_host.hpp"

namespace demcontact_lammps {

/// The deck's names of the law's parameters (messages use them), and the
/// core's dialect for LAMMPS in the deck's `units` style (`unit_style`).
inline demcontact::host::Names names(const char *unit_style = "si") {
  demcontact::host::Names n = {"law",
                                            "separation",
                                            "tangential",
                                            "restitution",
                                            "stiffness",
                                            "reference_speed",
                                            "tangential_stiffness",
                                            "tangential_damping_ratio",
                                            "max_impact_speed",
                                            false,
                                            true,
                                            NULL,
                                            NULL,
                                            dc_dialect()};
  n.dialect.host = DC_HOST_LAMMPS;
  n.dialect.units = demcontact::host::units_of(unit_style);
  n.dialect.quoted = 0;
  n.dialect.prefix = "";
  n.dialect.lines[0] = "pair_style demcontact";
  n.dialect.lines[1] = "pair_coeff I J";
  n.dialect.lines[2] = "pair_coeff I I";
  n.dialect.time_step = "timestep";
  return n;
}

/// The law keywords, for "unknown keyword" messages.
inline const char *law_keywords() {
  return "law, separation, tangential, integration, stiffness, reference_speed, tangential_stiffness, "
         "tangential_damping_ratio, max_impact_speed";
}

inline bool parse_number(const char *text, double &out) {
  char *end = nullptr;
  out = std::strtod(text, &end);
  return end != text && *end == '\0';
}

/// A number for keyword `key`, or error->all naming it.
inline double number(LAMMPS_NS::Error *error, const char *who, const std::string &key, const char *value) {
  double x = 0.0;
  if (!parse_number(value, x)) error->all(FLERR, std::string(who) + ": " + key + " " + value + " is not a number");
  return x;
}

inline int choice(LAMMPS_NS::Error *error, const char *who, const demcontact::host::Choices &choices,
                  const std::string &key, const char *value) {
  for (const auto &c : choices)
    if (c.first == value) return c.second;
  error->all(FLERR, std::string(who) + ": " + key + " " + value + " is not one of " +
                        demcontact::host::quoted_list(choices));
  return -1;
}

/// Reads `key value` into `s` (or `max_impact_speed`) if `key` is a law
/// keyword; false otherwise.
inline bool law_keyword(LAMMPS_NS::Error *error, const char *who, const std::string &key, const char *value,
                        demcontact::host::Settings &s, double &max_impact_speed) {
  using namespace demcontact::host;
  if (key == "law") s.normal_model = choice(error, who, normal_models(), key, value);
  else if (key == "separation") s.separation = choice(error, who, separations(), key, value);
  else if (key == "tangential") {
    s.tangential_model = choice(error, who, tangential_models(), key, value);
    s.tangential_named = true;
  }
  else if (key == "integration") {
    std::string why;
    if (!integration_from_name(value, key, s.integration, why)) error->all(FLERR, std::string(who) + ": " + why);
  }
  else if (key == "stiffness") s.normal_stiffness = number(error, who, key, value);
  else if (key == "reference_speed") s.reference_speed = number(error, who, key, value);
  else if (key == "tangential_stiffness") s.tangential_stiffness = number(error, who, key, value);
  else if (key == "tangential_damping_ratio") s.tangential_damping_ratio = number(error, who, key, value);
  else if (key == "max_impact_speed") max_impact_speed = number(error, who, key, value);
  else return false;
  return true;
}

/// The law's keywords checked at once (with e = 1), so that a bad one stops
/// the deck at its own line.
inline void check_law(LAMMPS_NS::Error *error, const char *who, const demcontact::host::Settings &s,
                      double max_impact_speed) {
  std::string why;
  if (!demcontact::host::check_parameter(demcontact::host::MAX_IMPACT_SPEED, max_impact_speed, names(), why))
    error->all(FLERR, std::string(who) + ": " + why);
  demcontact::host::Settings probe_settings = s;
  probe_settings.max_impact_speed = max_impact_speed;
  dc_law *probe = demcontact::host::make_law(probe_settings, names(), why);
  if (!probe) error->all(FLERR, std::string(who) + ": " + why);
  dc_law_free(probe);
}

}  // namespace demcontact_lammps

#endif
