// deck_keywords.h - the law's deck keywords, shared by `pair_style
// demcontact`, `pair_coeff` and `fix wall/gran/demcontact` so all read them
// the same way: by the core's parameter table (LAMMPS's name of each row,
// and its scope: pair_style for the law's, pair_coeff I J for a type
// pair's, pair_coeff I I for an atom type's), into a dc_values set. A row
// added to the table with a LAMMPS name is a keyword here with no edit; the
// values' rules and messages are the core's (host layer).

#ifndef DEMCONTACT_LAMMPS_DECK_KEYWORDS_H
#define DEMCONTACT_LAMMPS_DECK_KEYWORDS_H

#include "error.h"

#include <cmath>
#include <cstdlib>
#include <string>

#include "../cpp/demcontact_host.hpp"

namespace demcontact_lammps {

/// The core's dialect for LAMMPS in the deck's `units` style
/// (`unit_style`): the deck's keywords are the table's LAMMPS names, each
/// scope written on its command.
inline dc_dialect dialect(const char *unit_style = "si") {
  return demcontact::host::dialect(DC_HOST_LAMMPS, demcontact::host::units_of(unit_style), false, "",
                                   "pair_style demcontact", "pair_coeff I J", "pair_coeff I I", "timestep");
}

/// The dialect of a wall fix: as dialect(), with every parameter written
/// on the fix's line (the wall is one contact: it takes every scope's).
inline dc_dialect wall_dialect(const char *unit_style = "si") {
  dc_dialect d = dialect(unit_style);
  for (int k = 0; k < 3; ++k) d.lines[k] = "fix ID group wall/gran/demcontact";
  return d;
}

/// Where a parameter of `scope` is written in a deck (the dialect's line).
inline std::string scope_line(dc_scope scope) {
  const dc_dialect d = dialect();
  return scope >= 0 && scope < 3 ? d.lines[scope] : "";
}

/// The host-level keyword `step_report yes|no` of `pair_style demcontact`
/// and `fix wall/gran/demcontact` (not a law parameter: the time-step
/// report printed at every run, demcontact::host::step_report): true if
/// `key` is it, with the value in `on`; another value stops LAMMPS.
inline bool step_report_keyword(LAMMPS_NS::Error *error, const std::string &who, const std::string &key,
                                const char *value, bool &on) {
  if (key != "step_report") return false;
  const std::string v = value;
  if (v != "yes" && v != "no")
    error->all(FLERR, who + ": step_report " + v + " is invalid: allowed yes (print the time-step report at "
                                                   "every run, the default) or no");
  on = v == "yes";
  return true;
}

/// Reads `key value` into `v` if the table has a parameter of `scope` that
/// LAMMPS names `key` (true); a value out of the row's range, or not one of
/// its names, stops LAMMPS with the core's message (in the units of
/// `unit_style`). False: no such keyword.
inline bool table_keyword(LAMMPS_NS::Error *error, const std::string &who, dc_scope scope, const std::string &key,
                          const char *value, dc_values &v, const char *unit_style) {
  dc_parameter p = 0;
  if (!demcontact::host::parameter_named(DC_HOST_LAMMPS, scope, key, p)) return false;
  std::string why;
  if (!demcontact::host::set_text(v, p, value, dialect(unit_style), why)) error->all(FLERR, who + ": " + why);
  return true;
}

/// The message for a keyword that is not one of `allowed` (the table's
/// names of the command's scopes, and the command's own words): where it
/// belongs if it is a parameter of another scope.
inline std::string unknown_keyword(const std::string &who, const std::string &what, const std::string &key,
                                   const std::string &allowed) {
  std::string s = who + ": unknown " + what + " " + key + " (allowed: " + allowed + ")";
  for (dc_scope scope = DC_SCOPE_LAW; scope <= DC_SCOPE_BODY; ++scope) {
    dc_parameter p = 0;
    if (demcontact::host::parameter_named(DC_HOST_LAMMPS, scope, key, p))
      s += ": " + key + " is a keyword of " + scope_line(scope);
  }
  return s;
}

inline bool parse_number(const char *text, double &out) {
  char *end = nullptr;
  out = std::strtod(text, &end);
  return end != text && *end == '\0';
}

/// A number for the shim's own keyword `key` (wall geometry and motion),
/// or error->all naming it.
inline double number(LAMMPS_NS::Error *error, const char *who, const std::string &key, const char *value) {
  double x = 0.0;
  if (!parse_number(value, x)) error->all(FLERR, std::string(who) + ": " + key + " " + value + " is not a number");
  return x;
}

/// The law's value set as the law is built from it: a friction of 0 is
/// left out, so that a named tangential spring stays (capped at 0) rather
/// than the law dropping it.
inline dc_values law_values(dc_values v) {
  if (demcontact::host::value_or(v, DC_PARAMETER_FRICTION, 1.0) == 0.0) dc_values_unset(&v, DC_PARAMETER_FRICTION);
  return v;
}

/// The value of `p` in `v`, or the table's default (NaN: none).
inline double value_or_default(const dc_values &v, dc_parameter p) {
  dc_parameter_info info;
  dc_error err;
  const double fallback = dc_parameter_describe(p, DC_HOST_LAMMPS, &info, &err) == DC_OK && info.has_default
                              ? info.default_value
                              : NAN;
  return demcontact::host::value_or(v, p, fallback);
}

/// The law's keywords (pair_style's, or a wall's) checked at once, so that
/// a bad one stops the deck at its own line: the law of `v` with e = 1
/// where no restitution is given. A parameter of a pair or a body that the
/// law needs and `v` lacks is left to the command that gives it.
inline void check_law(LAMMPS_NS::Error *error, const std::string &who, const dc_values &v, const char *unit_style) {
  dc_values probe = law_values(v);
  dc_error err;
  if (!((probe.given >> DC_PARAMETER_RESTITUTION) & 1u)) dc_values_set(&probe, DC_PARAMETER_RESTITUTION, 1.0, &err);
  dc_law *law = NULL;
  if (dc_law_from_values(&probe, &law, &err) == DC_OK) {
    dc_law_free(law);
    return;
  }
  dc_parameter_info info;
  dc_error e2;
  if (err.rule == DC_RULE_MISSING && dc_parameter_describe(err.parameter, DC_HOST_LAMMPS, &info, &e2) == DC_OK &&
      info.scope != DC_SCOPE_LAW)
    return;
  std::string why;
  law = demcontact::host::make_law(probe, dialect(unit_style), why);
  if (!law) error->all(FLERR, who + ": " + why);
  dc_law_free(law);
}

}  // namespace demcontact_lammps

#endif
