/*
 * normal_model_demcontact.h - the demcontact contact law as a LIGGGHTS 3.8
 * granular model ("pair_style gran model demcontact tangential history",
 * "fix wall/gran model demcontact tangential history ...").
 *
 * Licence: this file includes LIGGGHTS's headers (GPL-2.0-or-later) and is
 * distributed under the same terms, as the whole liggghts-plugin/ package
 * (liggghts-plugin/Cargo.toml); the core it calls is MIT OR Apache-2.0.
 *
 * What this shim owns (everything else is the core's or the shared host
 * layer's, cpp/demcontact_host.hpp: names, config and parameter rules,
 * material pair, torque): LIGGGHTS's model interface (settings, history
 * layout, property fixes, the per-contact data structs), the per-type-pair
 * law table, the time-step check at init over LIGGGHTS's atoms and MPI
 * ranks, the count of contacts whose overlap reached R* with its report at
 * the end of each run (run_report.cpp), the reading of youngsModulus ahead
 * of LIGGGHTS's `hard_particles` rule, and the LIGGGHTS error/warning
 * calls.
 *
 * This shim only moves data. For every contact it
 *   - takes LIGGGHTS's own contact kinematics (SurfaceModel<SURFACE_DEFAULT>:
 *     overlap, unit normal from j to i, relative velocity at the contact
 *     point including rotation),
 *   - forms the pair constants m*, R* (per contact) and E*, G*, mu (per type
 *     pair, through the core's dc_pair_from_spheres from LIGGGHTS's material
 *     fixes youngsModulus, poissonsRatio, coefficientFriction),
 *   - calls the Rust core (dc_law_evaluate) with the per-contact state kept in
 *     LIGGGHTS's contact history, and
 *   - applies the returned force and the torque of its tangential part.
 * All contact physics (normal force, damping calibrated from
 * coefficientRestitution, separation criterion, Mindlin tangential spring
 * with Coulomb slider) is computed by the core; see docs/liggghts.md.
 *
 * Why a full ContactModel specialisation instead of NormalModel<> plus
 * LIGGGHTS's TangentialModel<TANGENTIAL_HISTORY>: the core computes normal
 * and tangential force together (the Coulomb limit and the force-based
 * release of the tangential spring depend on the normal force state), so the
 * LIGGGHTS tangential model must not add a second tangential force. The
 * registered style is GranStyle<DEMCONTACT, TANGENTIAL_HISTORY, ...>, so
 * `tangential history` keeps its LIGGGHTS meaning (a history-based tangential
 * spring with a Coulomb limit, history in the contact history); it is
 * evaluated by the core with the Mindlin stiffness k_t = 8 G* sqrt(R* delta).
 * `tangential off` (or no tangential keyword) gives frictionless contacts.
 * LIGGGHTS's own cohesion (sjkr, sjkr2) and rolling-friction (cdt, epsd,
 * epsd2, epsd3) models run after it, as in LIGGGHTS's generic ContactModel:
 * the cohesion adds its force on top of ours, the rolling model reads our
 * normal force and the stiffnesses the core gives (dc_law_stiffness).
 */
#ifndef DEMCONTACT_LIGGGHTS_NORMAL_MODEL_DEMCONTACT_H
#define DEMCONTACT_LIGGGHTS_NORMAL_MODEL_DEMCONTACT_H

#include <mpi.h>

#include <climits>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "contact_models.h"
#include "error.h"
#include "fix_property_global.h"
#include "fix_wall_gran.h"
#include "force.h"
#include "global_properties.h"
#include "modify.h"
#include "neighbor.h"
#include "properties.h"
#include "settings.h"
#include "surface_model_default.h"
#include "update.h"

#include "demcontact.h"
#include "demcontact_host.hpp"
#include "demcontact_validity.hpp"

namespace LIGGGHTS {
namespace ContactModels {

/* Identifier of the demcontact normal model in LIGGGHTS's model tables.
   Built-in normal models use 0..12 (NORMAL_OFF = 9); ids are 6-bit fields of
   the style hash code (Utils::generate_gran_hashcode). */
static const int DEMCONTACT = 42;

}  // namespace ContactModels
}  // namespace LIGGGHTS

namespace demcontact_liggghts {

/* Registers an enumerated keyword (e.g. "law tsuji|linear|hertz") in a
   LIGGGHTS Settings object. LIGGGHTS 3.8's Settings only offers on/off,
   yes/no and double settings publicly; this helper (settings_access.cpp)
   inserts LIGGGHTS's own EnumSetting<int>, so parsing, the "unknown option"
   error message and keyword order behave exactly as for built-in options. */
void register_enum_setting(Settings &settings, const char *name,
                           const std::vector<std::pair<std::string, int> > &options,
                           const char *default_option, int &target);

/* The tally of contacts whose overlap reached R* of the model `who`, kept
   by the fix `id` (style demcontact/run_report, created on the first call)
   that warns once at the end of every run with the count over all ranks
   and the largest overlap / R*, and starts the next run's tally at zero
   (run_report.cpp). */
demcontact::host::DeepOverlaps *run_tally(LAMMPS_NS::LAMMPS *lmp, const std::string &id,
                                          const std::string &who);

/* LIGGGHTS refuses a youngsModulus above this value [Pa] in SI units
   (1e10 in CGS units, in its unit) unless the deck says `hard_particles
   yes` (MODEL_PARAMS::createYoungsModulus, its message "youngsModulus <=
   1e9 required for SI units"). */
static const double LIGGGHTS_MAX_YOUNG_SI = 1e9;
static const double LIGGGHTS_MAX_YOUNG_CGS = 1e10;

/* Default of `max_impact_speed` [m/s]: the largest normal impact speed the
   time-step check at init assumes (docs/liggghts.md). */
static const double DEFAULT_MAX_IMPACT_SPEED = 10.0;

/* Layout of the per-contact history this model registers. */
static const int HISTORY_STATE = 0;  // dc_contact_state, DC_CONTACT_STATE_DOUBLES doubles
static const int HISTORY_LAST_STEP = DC_CONTACT_STATE_DOUBLES;  // step of the last update
static const int HISTORY_DOUBLES = DC_CONTACT_STATE_DOUBLES + 1;

// The state is evaluated in place in the history (an array of doubles).
static_assert(sizeof(dc_contact_state) == DC_CONTACT_STATE_DOUBLES * sizeof(double),
              "dc_contact_state must be a plain array of DC_CONTACT_STATE_DOUBLES doubles");

/* LIGGGHTS's names of the history values, one per double of
   dc_contact_state (in its order) and the step stamp. */
static const char *const HISTORY_NAMES[] = {
    "demcontact_tangential_force_x",    "demcontact_tangential_force_y",
    "demcontact_tangential_force_z",    "demcontact_previous_overlap_rate",
    "demcontact_previous_normal_force", "demcontact_previous_reach",
    "demcontact_last_step"};
static_assert(sizeof(HISTORY_NAMES) / sizeof(HISTORY_NAMES[0]) == HISTORY_DOUBLES,
              "one history name per double of dc_contact_state, and the step stamp");

/* LIGGGHTS's newton flag of history value k: "1" (the value changes sign
   when i and j swap) for the tangential spring force on i, "0" for the
   rest (the step average's rate, force and reach are the same seen from
   either body; the step stamp). */
inline const char *history_newton_flag(int k) {
  const size_t at = size_t(k) * sizeof(double), ft = offsetof(dc_contact_state, tangential_force);
  return at >= ft && at < ft + sizeof(dc_contact_state::tangential_force) ? "1" : "0";
}

}  // namespace demcontact_liggghts

namespace LIGGGHTS {
namespace ContactModels {

template <>
class NormalModel<DEMCONTACT> : public NormalModelBase {
 public:
  NormalModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *c)
      : NormalModelBase(lmp, hsetup, c),
        cmb_(c),
        hsetup_(hsetup),
        deep_(NULL),
        law_kind_(DC_NORMAL_TSUJI),
        separation_(DC_SEPARATION_FORCE),
        integration_(DC_INTEGRATION_POINT),
        stiffness_(0.0),
        reference_speed_(0.0),
        max_impact_speed_(demcontact_liggghts::DEFAULT_MAX_IMPACT_SPEED),
        tangential_damping_ratio_(0.0),
        pass_step_(NAN),
        previous_pass_step_(NAN),
        warned_impact_(false),
        friction_(true),
        history_offset_(-1),
        ntypes_(0),
        youngs_(NULL),
        poisson_(NULL),
        restitution_(NULL),
        friction_coeff_(NULL) {}

  ~NormalModel() { free_laws(); }

  /* Set by the ContactModel from the style's tangential id. */
  void set_friction(bool on) { friction_ = on; }

  void registerSettings(Settings &settings) {
    // the option lists are the core's names (every normal model, every
    // separation criterion)
    demcontact_liggghts::register_enum_setting(settings, "law", demcontact::host::normal_models(),
                                               dc_normal_model_name(DC_NORMAL_TSUJI), law_kind_);
    demcontact_liggghts::register_enum_setting(settings, "separation", demcontact::host::separations(),
                                               dc_separation_name(DC_SEPARATION_FORCE), separation_);
    demcontact_liggghts::register_enum_setting(settings, "integration", demcontact::host::integrations(),
                                               dc_integration_name(DC_INTEGRATION_POINT), integration_);
    settings.registerDoubleSetting("stiffness", stiffness_, 0.0);
    settings.registerDoubleSetting("reference_speed", reference_speed_, 0.0);
    settings.registerDoubleSetting("max_impact_speed", max_impact_speed_,
                                   demcontact_liggghts::DEFAULT_MAX_IMPACT_SPEED);
    settings.registerDoubleSetting("tangential_damping_ratio", tangential_damping_ratio_, 0.0);
  }

  void postSettings(IContactHistorySetup *hsetup, ContactModelBase *cmb) {
    // Per-contact state: dc_contact_state (the tangential spring force on i,
    // whose sign flips when i and j swap: newton flag "1"; the step
    // average's last rate, force and reach, which do not: "0") and the step
    // of its last update (to recognise a contact that ended while the pair
    // stayed in the neighbour list, see surfacesIntersect).
    using demcontact_liggghts::HISTORY_NAMES;
    using demcontact_liggghts::history_newton_flag;
    history_offset_ = hsetup->add_history_value(HISTORY_NAMES[0], history_newton_flag(0));
    for (int k = 1; k < demcontact_liggghts::HISTORY_DOUBLES; ++k) {
      const int off = hsetup->add_history_value(HISTORY_NAMES[k], history_newton_flag(k));
      if (off != history_offset_ + k)
        error->all(FLERR, "model demcontact: contact history values are not contiguous");
    }
    cmb->add_history_offset("demcontact_state", history_offset_);
    check_settings();
  }

  void connectToProperties(PropertyRegistry &registry) {
    const char *caller = cmb_->is_wall() ? "fix wall/gran model demcontact"
                                         : "pair_style gran model demcontact";
    check_hard_particles(registry.max_type());
    registry.registerProperty("youngsModulus", &MODEL_PARAMS::createYoungsModulus);
    registry.registerProperty("poissonsRatio", &MODEL_PARAMS::createPoissonsRatio);
    // No LIGGGHTS sanity check on e (it demands e > 0.05): the core checks
    // e in (0, 1] and names the type pair below.
    registry.registerProperty("coefficientRestitution", &MODEL_PARAMS::createCoeffRest, false);
    registry.registerProperty("coefficientFriction", &MODEL_PARAMS::createCoeffFrict);
    registry.connect("youngsModulus", youngs_, caller);
    registry.connect("poissonsRatio", poisson_, caller);
    registry.connect("coefficientRestitution", restitution_, caller);
    if (friction_) registry.connect("coefficientFriction", friction_coeff_, caller);
    else refuse_unused_friction(registry.max_type(), caller);
    build_laws(registry.max_type());
    check_timestep();
    deep_ = demcontact_liggghts::run_tally(lmp, run_report_id(), run_report_who());
  }

  /* `tangential off` beside a coefficientFriction > 0 of the deck: that
     friction would not act, which is refused (every host's rule: a given
     friction is never ignored), naming the keyword that switches it on. */
  void refuse_unused_friction(int ntypes, const char *caller) {
    Fix *f = modify->find_fix_property("coefficientFriction", "property/global", "peratomtypepair", ntypes, ntypes,
                                       caller, false);
    if (!f) return;
    FixPropertyGlobal *g = static_cast<FixPropertyGlobal *>(f);
    for (int i = 0; i < ntypes; ++i)
      for (int j = 0; j < ntypes; ++j) {
        const double mu = g->compute_array(i, j);
        if (mu > 0.0) {
          char buf[512];
          snprintf(buf, sizeof(buf),
                   "%s: coefficientFriction = %g (atom types %d and %d) is given but tangential off makes the "
                   "contacts frictionless: use tangential history for the friction to act, or set "
                   "coefficientFriction to 0",
                   caller, mu, i + 1, j + 1);
          error->all(FLERR, buf);
        }
      }
  }

  double stressStrainExponent() { return demcontact::host::stress_strain_exponent(law_kind_); }

  inline void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces,
                                ForceData &j_forces) {
    intersect<false>(sidata, i_forces, j_forces);
  }

  /* The contact's force from the core; with STIFFNESS (a rolling-friction
     model follows) also sidata.kn and sidata.kt, the stiffnesses LIGGGHTS's
     own normal models set and its rolling models read: the spring's secant
     F_s/delta and the tangential k_t from the core (dc_law_stiffness), 0 for
     a contact that carries no force this step (released by the force
     criterion). */
  template <bool STIFFNESS>
  inline void intersect(SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces) {
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_NORMAL_MODEL;
    const TypePair &tp = pairs_[sidata.itype * (ntypes_ + 1) + sidata.jtype];

    dc_pair pair;
    pair.effective_mass = sidata.meff;
    pair.effective_radius =
        sidata.is_wall ? sidata.radi : sidata.radi * sidata.radj / (sidata.radi + sidata.radj);
    pair.effective_young = tp.young;
    pair.effective_shear = tp.shear;
    pair.friction = tp.friction;

    dc_contact contact;
    contact.overlap = sidata.deltan;
    contact.normal[0] = sidata.en[0];
    contact.normal[1] = sidata.en[1];
    contact.normal[2] = sidata.en[2];
    // v_i - v_j at the contact point: normal part plus LIGGGHTS's tangential
    // relative velocity (which includes the rotation of both bodies).
    contact.relative_velocity[0] = sidata.vn * sidata.en[0] + sidata.vtr1;
    contact.relative_velocity[1] = sidata.vn * sidata.en[1] + sidata.vtr2;
    contact.relative_velocity[2] = sidata.vn * sidata.en[2] + sidata.vtr3;
    contact.dt = update->dt;

    // LIGGGHTS keeps the history of a pair that stopped overlapping until the
    // next neighbour-list build and calls no model for it meanwhile, so a
    // contact continues only if this model updated it in its previous force
    // pass (or already in this one): each history carries the step of its
    // last update. Steps are compared with the step of the previous pass, not
    // with now - 1, because `reset_timestep` renumbers the steps between two
    // passes and must not end every contact. A model made anew
    // (read_restart) takes the previous pass to be now - 1: restart restores
    // the step number.
    double *const hist = &sidata.contact_history[history_offset_];
    const double now = static_cast<double>(update->ntimestep);
    const double last = hist[demcontact_liggghts::HISTORY_LAST_STEP];
    dc_force out;
    dc_status status;
    if (sidata.computeflag && sidata.shearupdate) {
      if (now != pass_step_) {
        previous_pass_step_ = std::isnan(pass_step_) ? now - 1.0 : pass_step_;
        pass_step_ = now;
      }
      const bool fresh = !(last == now || last == previous_pass_step_);
      // the core updates the state in place, in the contact history
      if (fresh) {
        std::memset(hist, 0, sizeof(dc_contact_state));
        if (std::fabs(sidata.vn) > max_impact_speed_ && !warned_impact_) warn_impact(sidata);
      }
      hist[demcontact_liggghts::HISTORY_LAST_STEP] = now;
      status = dc_law_evaluate(tp.law, &pair, &contact, reinterpret_cast<dc_contact_state *>(hist),
                               &out, NULL);
      // outside every law's validity: counted, warned at the run's end
      if (__builtin_expect(contact.overlap >= pair.effective_radius, 0))
        count_deep(sidata, contact.overlap, pair.effective_radius);
    } else {
      // force only (setup, compute pair/gran/local): the state is not
      // advanced; a contact continues if the latest pass updated it
      const bool fresh = std::isnan(pass_step_) ? !(last == now || last == now - 1.0) : last != pass_step_;
      dc_contact_state state;
      if (fresh)
        std::memset(&state, 0, sizeof(state));
      else
        std::memcpy(&state, hist, sizeof(state));
      status = dc_law_evaluate(tp.law, &pair, &contact, &state, &out, NULL);
    }
    if (status != DC_OK) report_contact_error(sidata, pair, contact);

    sidata.Fn = out.normal_force;
    if (STIFFNESS) {
      dc_stiffness k = {0.0, 0.0};
      if ((out.flags & DC_FLAG_ENGAGED) &&
          dc_law_stiffness(tp.law, &pair, contact.overlap, &k, NULL) != DC_OK)
        report_stiffness_error(sidata, pair, contact);
      sidata.kn = k.normal;
      sidata.kt = k.tangential;
    }
    // torques of the tangential force: -cri (n x F_t) on i, -crj (n x F_t) on j
    double tor[3];
    demcontact::host::normal_cross_tangential(sidata.en, out.tangential_force, tor);
    const double tor1 = tor[0], tor2 = tor[1], tor3 = tor[2];
    if (sidata.is_wall) {
      const double a = sidata.area_ratio;
      i_forces.delta_F[0] += a * out.force[0];
      i_forces.delta_F[1] += a * out.force[1];
      i_forces.delta_F[2] += a * out.force[2];
      i_forces.delta_torque[0] -= a * sidata.cri * tor1;
      i_forces.delta_torque[1] -= a * sidata.cri * tor2;
      i_forces.delta_torque[2] -= a * sidata.cri * tor3;
    } else {
      i_forces.delta_F[0] += out.force[0];
      i_forces.delta_F[1] += out.force[1];
      i_forces.delta_F[2] += out.force[2];
      j_forces.delta_F[0] -= out.force[0];
      j_forces.delta_F[1] -= out.force[1];
      j_forces.delta_F[2] -= out.force[2];
      i_forces.delta_torque[0] -= sidata.cri * tor1;
      i_forces.delta_torque[1] -= sidata.cri * tor2;
      i_forces.delta_torque[2] -= sidata.cri * tor3;
      j_forces.delta_torque[0] -= sidata.crj * tor1;
      j_forces.delta_torque[1] -= sidata.crj * tor2;
      j_forces.delta_torque[2] -= sidata.crj * tor3;
    }
  }

  void surfacesClose(SurfacesCloseData &scdata, ForceData &, ForceData &) {
    // Only reached with neigh_modify contact_distance_factor > 1: the
    // surfaces are apart, so the contact has ended.
    if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_NORMAL_MODEL;
    if (scdata.contact_history && scdata.computeflag && scdata.shearupdate)
      std::memset(&scdata.contact_history[history_offset_], 0,
                  sizeof(double) * demcontact_liggghts::HISTORY_DOUBLES);
  }

  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

 private:
  struct TypePair {
    dc_law *law;
    double young;     // E* [Pa]
    double shear;     // G* [Pa]
    double friction;  // mu
  };

  const char *who() const {
    return cmb_->is_wall() ? "fix wall/gran model demcontact" : "pair_style gran model demcontact";
  }

  /* The id of the wall fix (the model's contact-history owner is the fix
     wall/gran), or "" for the pair style. */
  std::string wall_id() const {
    return cmb_->is_wall() ? std::string(static_cast<LAMMPS_NS::FixWallGran *>(hsetup_)->id) : std::string();
  }
  std::string run_report_id() const {
    return cmb_->is_wall() ? "demcontact_run_report_wall_" + wall_id()
                           : std::string("demcontact_run_report_pair");
  }
  std::string run_report_who() const {
    return cmb_->is_wall() ? "fix " + wall_id() + " wall/gran model demcontact" : std::string(who());
  }

  /* A contact step whose overlap reached R*, counted once: a pair whose j
     is a ghost atom is evaluated on both ranks (newton off) and counted on
     the rank where i has the smaller atom id. */
  __attribute__((noinline, cold)) void count_deep(const SurfacesIntersectData &sidata, double overlap,
                                                  double effective_radius) {
    if (!deep_) return;
    if (!sidata.is_wall && sidata.j >= atom->nlocal && atom->tag[sidata.i] > atom->tag[sidata.j]) return;
    deep_->see(overlap, effective_radius);
  }

  /* LIGGGHTS's own check refuses a youngsModulus above 1e9 Pa (SI) unless
     the deck says `hard_particles yes`, with a message that names neither
     the type nor the value; the shim reads the same fix property/global
     before LIGGGHTS does and names them, the limit and the keyword. */
  void check_hard_particles(int ntypes) {
    if (atom->get_properties()->allow_hard_particles() || ntypes < 1) return;
    double limit;
    const char *units;
    if (std::strcmp(update->unit_style, "si") == 0) {
      limit = demcontact_liggghts::LIGGGHTS_MAX_YOUNG_SI;
      units = "SI units (Pa)";
    } else if (std::strcmp(update->unit_style, "cgs") == 0) {
      limit = demcontact_liggghts::LIGGGHTS_MAX_YOUNG_CGS;
      units = "CGS units (Ba)";
    } else {
      return;
    }
    // no such fix, or another length: LIGGGHTS's own message follows
    LAMMPS_NS::Fix *fix =
        modify->find_fix_property("youngsModulus", "property/global", "peratomtype", ntypes, 0, who(), false);
    if (!fix) return;
    LAMMPS_NS::FixPropertyGlobal *values = static_cast<LAMMPS_NS::FixPropertyGlobal *>(fix);
    for (int t = 1; t <= ntypes; ++t) {
      const double young = values->compute_vector(t - 1);
      if (!(young > limit)) continue;
      char buf[640];
      snprintf(buf, sizeof(buf),
               "%s: youngsModulus of atom type %d = %g is above %g, the largest LIGGGHTS accepts in %s "
               "without the command 'hard_particles yes'; add the line 'hard_particles yes' to the deck "
               "(before the first run) for stiff materials such as glass or steel",
               who(), t, young, limit, units);
      error->all(FLERR, buf);
    }
  }

  /* The deck's names of the law's parameters, for the core's messages. */
  demcontact::host::Names names(const char *restitution) const {
    demcontact::host::Names n = {"law",       "separation",       "tangential",
                                 restitution, "stiffness",        "reference_speed",
                                 NULL,        "tangential_damping_ratio", "max_impact_speed",
                                 false,       true,
                                 NULL,        NULL,
                                 dc_dialect()};
    n.dialect.host = DC_HOST_LIGGGHTS;
    n.dialect.units = DC_UNITS_SI;  // LIGGGHTS granular decks run in SI
    n.dialect.prefix = "";
    n.dialect.lines[0] = cmb_ && cmb_->is_wall() ? "fix ID all wall/gran model demcontact"
                                                 : "pair_style gran model demcontact";
    n.dialect.lines[1] = "fix ID all property/global {name} peratomtypepair N {value} ...";
    n.dialect.lines[2] = "fix ID all property/global {name} peratomtype {value} ...";
    n.dialect.time_step = "timestep";
    return n;
  }

  /* max_impact_speed, the one keyword outside the law's, with the core's
     rule (the law's keywords are checked when the laws are built). */
  void check_settings() {
    std::string why;
    if (!demcontact::host::check_parameter(demcontact::host::MAX_IMPACT_SPEED, max_impact_speed_,
                                           names("coefficientRestitution"), why)) {
      char buf[512];
      snprintf(buf, sizeof(buf), "%s: %s", who(), why.c_str());
      error->all(FLERR, buf);
    }
  }

  void free_laws() {
    for (size_t k = 0; k < pairs_.size(); ++k) dc_law_free(pairs_[k].law);
    pairs_.clear();
  }

  void build_laws(int ntypes) {
    free_laws();
    ntypes_ = ntypes;
    TypePair empty = {NULL, 0.0, 0.0, 0.0};
    pairs_.assign((ntypes + 1) * (ntypes + 1), empty);
    char buf[1024];
    for (int i = 1; i <= ntypes; ++i) {
      for (int j = 1; j <= ntypes; ++j) {
        TypePair &tp = pairs_[i * (ntypes + 1) + j];
        const double mu = friction_ ? friction_coeff_[i][j] : 0.0;
        // E*, G* and mu from the core
        dc_pair p;
        std::string bad;
        if (!demcontact::host::material_pair(youngs_[i], poisson_[i], youngs_[j], poisson_[j], mu, p,
                                             bad)) {
          snprintf(buf, sizeof(buf),
                   "%s: material of atom types %d and %d (youngsModulus, poissonsRatio, "
                   "coefficientFriction): %s",
                   who(), i, j, bad.c_str());
          error->all(FLERR, buf);
        }
        tp.young = p.effective_young;
        tp.shear = p.effective_shear;
        tp.friction = p.friction;

        demcontact::host::Settings set;
        set.normal_model = law_kind_;
        set.separation = separation_;
        // `tangential history` is the deck's Mindlin spring, with its
        // coefficientFriction; `tangential off` is none
        set.tangential_model = friction_ ? DC_TANGENTIAL_MINDLIN : DC_TANGENTIAL_NONE;
        set.tangential_named = true;
        // a friction > 0 is what the rule is about; 0 keeps the named
        // spring (capped at 0): rolling models read its k_t
        if (friction_ && mu > 0.0) set.friction = mu;
        set.max_impact_speed = max_impact_speed_;
        set.restitution = restitution_[i][j];
        set.normal_stiffness = stiffness_;
        set.reference_speed = reference_speed_;
        set.tangential_damping_ratio = tangential_damping_ratio_;
        set.integration = integration_;
        char restitution[64];
        snprintf(restitution, sizeof(restitution), "coefficientRestitution %d %d", i, j);
        std::string why;
        tp.law = demcontact::host::make_law(set, names(restitution), why);
        if (!tp.law) {
          snprintf(buf, sizeof(buf), "%s: atom types %d and %d: %s", who(), i, j, why.c_str());
          error->all(FLERR, buf);
        }
      }
    }
  }

  /* The time step must be stable for the stiffest contact a run can see:
     the smallest particles of each type (smallest radius and mass, over all
     ranks) hitting at max_impact_speed. Types without atoms at init are not
     checked. */
  void check_timestep() {
    const int nt = ntypes_;
    const double dt = update->dt;
    std::string why;
    if (!demcontact::host::check_time_step_value(dt, "timestep", why)) report_setting(why);
    std::vector<double> rmin(nt + 1, INFINITY), mmin(nt + 1, INFINITY);
    const int nlocal = atom->nlocal;
    const int *type = atom->type;
    int bad = -1;  // first local atom the law cannot use
    for (int k = 0; k < nlocal; ++k) {
      const int t = type[k];
      const double r = atom->radius ? atom->radius[k] : NAN;
      const double m = atom->rmass ? atom->rmass[k] : atom->mass[t];
      if (bad < 0 && (!(r > 0.0) || !std::isfinite(r) || !(m > 0.0) || !std::isfinite(m))) bad = k;
      if (r < rmin[t]) rmin[t] = r;
      if (m < mmin[t]) mmin[t] = m;
    }
    check_atoms(bad);
    std::vector<double> rall(nt + 1), mall(nt + 1);
    MPI_Allreduce(&rmin[0], &rall[0], nt + 1, MPI_DOUBLE, MPI_MIN, world);
    MPI_Allreduce(&mmin[0], &mall[0], nt + 1, MPI_DOUBLE, MPI_MIN, world);
    for (int i = 1; i <= nt; ++i) {
      if (!std::isfinite(rall[i]) || !std::isfinite(mall[i])) continue;
      for (int j = 1; j <= nt; ++j) {
        const bool wall = cmb_->is_wall();
        if (!wall && (!std::isfinite(rall[j]) || !std::isfinite(mall[j]))) continue;
        const TypePair &tp = pairs_[i * (nt + 1) + j];
        dc_pair p;
        p.effective_mass = wall ? mall[i] : demcontact::host::effective_mass(mall[i], mall[j]);
        p.effective_radius = wall ? rall[i] : demcontact::host::effective_radius(rall[i], rall[j]);
        p.effective_young = tp.young;
        p.effective_shear = tp.shear;
        p.friction = tp.friction;
        char contact[128];
        snprintf(contact, sizeof(contact), "contacts between atom types %d and %d%s", i, j, wall ? " (wall)" : "");
        if (!demcontact::host::check_timestep(tp.law, p, max_impact_speed_, dt, "timestep", contact,
                                              names("coefficientRestitution"), why))
          report_setting(why);
      }
    }
  }

  /* error->all with `why` after who(). */
  void report_setting(const std::string &why) {
    char buf[1024];
    snprintf(buf, sizeof(buf), "%s: %s", who(), why.c_str());
    error->all(FLERR, buf);
  }

  /* An atom whose radius or mass the law cannot use (zero diameter, say),
     named before the law sees it (the core would name m* = NaN): `bad` is
     a local index or -1 on each rank; every rank stops with the message of
     the atom with the smallest id (error->all: nothing lost to MPI_Abort). */
  void check_atoms(int bad) {
    int tag = bad >= 0 ? int(atom->tag[bad]) : INT_MAX, first = INT_MAX;
    MPI_Allreduce(&tag, &first, 1, MPI_INT, MPI_MIN, world);
    if (first == INT_MAX) return;
    double mine[3] = {0.0, 0.0, 0.0}, found[3];
    if (tag == first) {
      mine[0] = atom->radius ? atom->radius[bad] : NAN;
      mine[1] = atom->rmass ? atom->rmass[bad] : atom->mass[atom->type[bad]];
      mine[2] = atom->type[bad];
    }
    MPI_Allreduce(mine, found, 3, MPI_DOUBLE, MPI_SUM, world);
    bad_atom(first, int(found[2]), found[0], found[1], true);
  }

  __attribute__((noinline, cold)) void bad_atom(int tag, int type, double r, double m, bool all) {
    char buf[512];
    snprintf(buf, sizeof(buf),
             "%s: atom %d (type %d) has diameter %g m and mass %g kg: both must be finite and > 0 "
             "(set ... diameter/density, create_atoms, fix insert)",
             who(), tag, type, 2.0 * r, m);
    if (all)
      error->all(FLERR, buf);
    else
      error->one(FLERR, buf);
  }

  /* Once per model: the first contact whose normal impact speed exceeds the
     speed the time-step check at init assumed (the step may be unstable for
     it). */
  __attribute__((noinline, cold)) void warn_impact(const SurfacesIntersectData &sidata) {
    warned_impact_ = true;
    char buf[512];
    snprintf(buf, sizeof(buf),
             "%s: an impact at %g m/s (atom %d with %s %d at step " BIGINT_FORMAT
             ") exceeds max_impact_speed = %g m/s, the speed the time-step check assumed; the time "
             "step may be unstable for it (raise max_impact_speed to have it checked; warned once)",
             who(), std::fabs(sidata.vn), int(atom->tag[sidata.i]),
             sidata.is_wall ? "wall type" : "atom",
             sidata.is_wall ? sidata.jtype : int(atom->tag[sidata.j]), update->ntimestep,
             max_impact_speed_);
    error->warning(FLERR, buf);
  }

  __attribute__((noinline, cold)) void report_stiffness_error(const SurfacesIntersectData &sidata,
                                                              const dc_pair &pair,
                                                              const dc_contact &contact) {
    dc_stiffness k;
    dc_error err;
    err.message[0] = '\0';
    const dc_status st = dc_law_stiffness(pairs_[sidata.itype * (ntypes_ + 1) + sidata.jtype].law,
                                          &pair, contact.overlap, &k, &err);
    char buf[1024];
    snprintf(buf, sizeof(buf),
             "%s: stiffness for the rolling_friction model, contact of atom %d (type %d) with %s %d "
             "at step " BIGINT_FORMAT ": %s (%s)",
             who(), atom->tag[sidata.i], sidata.itype, sidata.is_wall ? "wall type" : "atom",
             sidata.is_wall ? sidata.jtype : atom->tag[sidata.j], update->ntimestep, err.message,
             dc_status_name(st));
    error->one(FLERR, buf);
  }

 public:
  /* LIGGGHTS's cohesion models can take their force off the normal force
     the tangential model's Coulomb limit sees (`tangential_reduce on`); the
     core computes the tangential force with its own normal force, before the
     cohesion is added, so that keyword is refused with `tangential
     history` (ContactModel::postSettings). */
  void check_tangential_reduce(bool tangential_reduce, const char *cohesion) {
    if (!(tangential_reduce && friction_)) return;
    std::vector<std::string> ok(1, "off");
    const std::string why =
        std::string(who()) + ": " +
        demcontact::host::not_supported(
            std::string("cohesion ") + cohesion + " with tangential_reduce", "on",
            "model demcontact tangential history", ok,
            "demcontact's Coulomb limit uses its own normal force; the cohesion is added on top");
    error->all(FLERR, why.c_str());
  }

 private:
  __attribute__((noinline, cold)) void report_contact_error(const SurfacesIntersectData &sidata,
                                                            const dc_pair &pair,
                                                            const dc_contact &contact) {
    const TypePair &tp = pairs_[sidata.itype * (ntypes_ + 1) + sidata.jtype];
    if (!(sidata.radi > 0.0) || !(sidata.meff > 0.0) || !std::isfinite(sidata.meff) ||
        (!sidata.is_wall && !(sidata.radj > 0.0))) {
      // a body the law cannot use: name its diameter and mass, not m* or R*
      const bool i_bad = !(sidata.radi > 0.0) || !(sidata.mi > 0.0);
      const int k = i_bad || sidata.is_wall ? sidata.i : sidata.j;
      bad_atom(int(atom->tag[k]), atom->type[k], atom->radius[k],
               atom->rmass ? atom->rmass[k] : atom->mass[atom->type[k]], false);
    }
    if (sidata.is_wall &&
        !(std::isfinite(sidata.en[0]) && std::isfinite(sidata.en[1]) && std::isfinite(sidata.en[2]))) {
      // LIGGGHTS's wall distance is unsigned: its contact normal is the
      // distance vector over its length, 0/0 for a centre on the surface
      // (the one place a wall contact's overlap reaches R* = R)
      char buf[512];
      snprintf(buf, sizeof(buf),
               "%s: atom %d (type %d) has its centre on the surface of wall type %d at step " BIGINT_FORMAT
               " (overlap %g m = its radius): the contact normal is undefined there (LIGGGHTS's distance "
               "vector to the wall is zero)",
               who(), int(atom->tag[sidata.i]), sidata.itype, sidata.jtype, update->ntimestep, contact.overlap);
      error->one(FLERR, buf);
    }
    dc_contact_state scratch;
    std::memset(&scratch, 0, sizeof(scratch));
    dc_force out;
    dc_error err;
    err.message[0] = '\0';
    const dc_status st = dc_law_evaluate(tp.law, &pair, &contact, &scratch, &out, &err);
    char buf[1024];
    snprintf(buf, sizeof(buf),
             "%s: contact of atom %d (type %d) with %s %d at step " BIGINT_FORMAT
             ": %s (%s); overlap %g m, m* %g kg, R* %g m",
             who(), atom->tag[sidata.i], sidata.itype, sidata.is_wall ? "wall type" : "atom",
             sidata.is_wall ? sidata.jtype : atom->tag[sidata.j], update->ntimestep,
             err.message, dc_status_name(st), contact.overlap, pair.effective_mass,
             pair.effective_radius);
    error->one(FLERR, buf);
  }

  ContactModelBase *cmb_;
  IContactHistorySetup *hsetup_;
  demcontact::host::DeepOverlaps *deep_;  // this run's tally, kept by the run-report fix
  int law_kind_;
  int separation_;
  int integration_;
  double stiffness_;
  double reference_speed_;
  double max_impact_speed_;
  double tangential_damping_ratio_;
  double pass_step_;           // step of the latest force pass that updated histories
  double previous_pass_step_;  // step of the pass before it
  bool warned_impact_;
  bool friction_;
  int history_offset_;
  int ntypes_;
  double *youngs_;
  double *poisson_;
  double **restitution_;
  double **friction_coeff_;
  std::vector<TypePair> pairs_;
};

/* The contact model of `model demcontact [tangential history|off]
   [cohesion sjkr|sjkr2] [rolling_friction cdt|epsd|epsd2|epsd3]`:
   LIGGGHTS's default surface model for the kinematics, the core for the
   normal and tangential force, then LIGGGHTS's own cohesion and
   rolling-friction models, in the order and with the data of LIGGGHTS's
   ContactModel<Style> (contact_models.h): the cohesion adds its force on top
   of ours; the rolling model reads the normal force we set (sidata.Fn) and
   the stiffnesses (sidata.kn, kt). registration.cpp registers the
   combinations and refuses the others in the deck's words. */
template <int TANGENTIAL, int COHESION, int ROLLING>
class ContactModel<GranStyle<DEMCONTACT, TANGENTIAL, COHESION, ROLLING, SURFACE_DEFAULT> >
    : public ContactModelBase {
  typedef GranStyle<DEMCONTACT, TANGENTIAL, COHESION, ROLLING, SURFACE_DEFAULT> Style;
  SurfaceModel<SURFACE_DEFAULT> surfaceModel;
  NormalModel<DEMCONTACT> normalModel;
  CohesionModel<COHESION> cohesionModel;
  RollingModel<ROLLING> rollingModel;
  bool tangential_reduce_;  // the cohesion model's keyword, read to refuse it (postSettings)

 public:
  static const int64_t STYLE_HASHCODE = Style::HASHCODE;

  ContactModel(LAMMPS *lmp, IContactHistorySetup *hsetup, bool is_wall, const int64_t)
      : ContactModelBase(lmp, is_wall),
        surfaceModel(lmp, hsetup, this),
        normalModel(lmp, hsetup, this),
        cohesionModel(lmp, hsetup, this),
        rollingModel(lmp, hsetup, this),
        tangential_reduce_(false) {
    normalModel.set_friction(TANGENTIAL == TANGENTIAL_HISTORY);
  }

  int64_t hashcode() { return STYLE_HASHCODE; }

  inline void registerSettings(Settings &settings) {
    surfaceModel.registerSettings(settings);
    normalModel.registerSettings(settings);
    cohesionModel.registerSettings(settings);
    rollingModel.registerSettings(settings);
    // a second target of the cohesion model's own setting (LIGGGHTS's
    // Settings sets every registered target)
    if (COHESION != COHESION_OFF) settings.registerOnOff("tangential_reduce", tangential_reduce_, false);
  }
  inline void postSettings(IContactHistorySetup *hsetup) {
    surfaceModel.postSettings(hsetup, this);
    normalModel.postSettings(hsetup, this);
    cohesionModel.postSettings(hsetup, this);
    rollingModel.postSettings(hsetup, this);
    if (COHESION != COHESION_OFF)
      normalModel.check_tangential_reduce(tangential_reduce_, COHESION == COHESION_SJKR ? "sjkr" : "sjkr2");
  }
  inline void connectToProperties(PropertyRegistry &registry) {
    surfaceModel.connectToProperties(registry);
    normalModel.connectToProperties(registry);
    cohesionModel.connectToProperties(registry);
    rollingModel.connectToProperties(registry);
  }
  inline void beginPass(SurfacesIntersectData &sidata, ForceData &fi, ForceData &fj) {
    surfaceModel.beginPass(sidata, fi, fj);
    normalModel.beginPass(sidata, fi, fj);
    cohesionModel.beginPass(sidata, fi, fj);
    rollingModel.beginPass(sidata, fi, fj);
  }
  inline void endPass(SurfacesIntersectData &sidata, ForceData &fi, ForceData &fj) {
    rollingModel.endPass(sidata, fi, fj);
    cohesionModel.endPass(sidata, fi, fj);
    normalModel.endPass(sidata, fi, fj);
    surfaceModel.endPass(sidata, fi, fj);
  }
  inline double stressStrainExponent() { return normalModel.stressStrainExponent(); }
  void tally_pp(double val, int i, int j, int index) { surfaceModel.tally_pp(val, i, j, index); }
  void tally_pw(double val, int i, int j, int index) { surfaceModel.tally_pw(val, i, j, index); }
  inline bool checkSurfaceIntersect(SurfacesIntersectData &sidata) {
    return surfaceModel.checkSurfaceIntersect(sidata);
  }
  inline void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &fi, ForceData &fj) {
    surfaceModel.surfacesIntersect(sidata, fi, fj);
    normalModel.template intersect<ROLLING != ROLLING_OFF>(sidata, fi, fj);
    cohesionModel.surfacesIntersect(sidata, fi, fj);
    rollingModel.surfacesIntersect(sidata, fi, fj);
  }
  inline void endSurfacesIntersect(SurfacesIntersectData &sidata, class TriMesh *mesh,
                                   ForceData &fi, ForceData &fj) {
    surfaceModel.endSurfacesIntersect(sidata, mesh, fi.delta_F);
    cohesionModel.endSurfacesIntersect(sidata, fi, fj);
  }
  inline void surfacesClose(SurfacesCloseData &scdata, ForceData &fi, ForceData &fj) {
    surfaceModel.surfacesClose(scdata, fi, fj);
    normalModel.surfacesClose(scdata, fi, fj);
    cohesionModel.surfacesClose(scdata, fi, fj);
    rollingModel.surfacesClose(scdata, fi, fj);
  }
  bool contact_match(const std::string mtype, const std::string model) {
    if (mtype.compare("surface") == 0)
      return Style::SURFACE == Factory::instance().getSurfaceModelId(model);
    if (mtype.compare("normal") == 0)
      return Style::MODEL == Factory::instance().getNormalModelId(model);
    if (mtype.compare("cohesion") == 0)
      return Style::COHESION == Factory::instance().getCohesionModelId(model);
    if (mtype.compare("tangential") == 0)
      return Style::TANGENTIAL == Factory::instance().getTangentialModelId(model);
    if (mtype.compare("rolling_friction") == 0)
      return Style::ROLLING == Factory::instance().getRollingModelId(model);
    return false;
  }
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif
