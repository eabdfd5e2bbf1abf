// pair_demcontact.cpp - see pair_demcontact.h for what this shim owns.
//
// Deck syntax (docs/lammps.md):
//   pair_style demcontact [law L] [separation S] [tangential T] [integration I] [stiffness k]
//                         [reference_speed v] [tangential_stiffness kt]
//                         [tangential_damping_ratio r] [max_impact_speed v]
//   pair_coeff I J [youngs_modulus E] [poisson_ratio nu] [restitution e] [friction mu]
// E and nu belong to the atom types (every type in I and J gets them); e and
// mu belong to the type pair, and a pair without its own takes the mean e and
// the smaller mu of the two types' own pairs (I I and J J).
// Warnings: at the end of every run, of the contacts whose overlap reached
// R*; once, of the first impact faster than max_impact_speed, and at init of
// a LAMMPS granular wall fix beside it (its walls follow another law).

#include "pair_demcontact.h"

#include "deck_keywords.h"
#include "run_warnings.h"

#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "error.h"
#include "fix.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstddef>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
const char *const WHO = "pair_style demcontact";
}  // namespace

using demcontact_lammps::names;

PairDemContact::PairDemContact(LAMMPS *lmp) : PairGranHookeHistory(lmp) {
  size_history = DC_CONTACT_STATE_DOUBLES;
  max_impact_speed_ = 10.0;
  restartinfo = 1;
  // write_data writes the pair coefficients (Pair Coeffs / PairIJ Coeffs),
  // which read_data hands back to coeff()
  writedata = 1;
  // The state holds the tangential spring force on i, which changes sign
  // with the roles of i and j, and the step average's last rate, force and
  // reach, which do not: LAMMPS's default transfer negates every value, so
  // the pair transfers its own (transfer_history).
  nondefault_history_transfer = 1;
}

// The history of the pair seen from the other atom (FixNeighHistory, when it
// re-stores a pair from j's side): the tangential force on i is minus that
// on j, the rest of dc_contact_state is the same from either side.
void PairDemContact::transfer_history(double *source, double *target) {
  static_assert(sizeof(dc_contact_state) == DC_CONTACT_STATE_DOUBLES * sizeof(double),
                "dc_contact_state is a plain array of DC_CONTACT_STATE_DOUBLES doubles");
  const int ft = offsetof(dc_contact_state, tangential_force) / sizeof(double);
  const int nft = sizeof(dc_contact_state::tangential_force) / sizeof(double);
  for (int k = 0; k < size_history; k++) target[k] = k >= ft && k < ft + nft ? -source[k] : source[k];
}

namespace {
const char *const RUN_FIX = "DEMCONTACT_PAIR_RUN";
}  // namespace

PairDemContact::~PairDemContact() {
  free_laws();
  if (!copymode && modify->find_fix(RUN_FIX) >= 0) modify->delete_fix(RUN_FIX);
}

void FixDemContactPairRun::post_run() {
  Pair *pair = force->pair_match("demcontact", 1);
  if (pair) static_cast<PairDemContact *>(pair)->end_of_run();
}

// Once per run, collective (post_run is called on every rank).
void PairDemContact::end_of_run() { demcontact_lammps::warn_deep_overlaps(lmp, deep_, WHO); }

// A pair computed on two ranks (newton off, j a ghost) is counted by the
// rank of the smaller tag only.
void PairDemContact::deep_contact(int i, int j, double overlap, double effective_radius) {
  if (force->newton_pair || j < atom->nlocal || atom->tag[i] < atom->tag[j])
    deep_.record(overlap / effective_radius);
}

// A new contact: its normal speed is the impact speed.
void PairDemContact::check_impact(int i, int j, const dc_contact &c) {
  const double vn = std::fabs(c.relative_velocity[0] * c.normal[0] + c.relative_velocity[1] * c.normal[1] +
                              c.relative_velocity[2] * c.normal[2]);
  if (!(vn > max_impact_speed_)) return;
  warned_impact_ = true;
  demcontact_lammps::warn_impact(lmp, WHO, vn, fmt::format("atoms {} and {}", atom->tag[i], atom->tag[j]),
                                 max_impact_speed_);
}

void PairDemContact::free_laws() {
  for (auto &p : pairs_) {
    dc_law_free(p.law);
    p.law = nullptr;
  }
}

void PairDemContact::grow(int ntypes) {
  if (ntypes == ntypes_) return;
  free_laws();
  ntypes_ = ntypes;
  const size_t n = static_cast<size_t>(ntypes + 1);
  young_.assign(n, NAN);  // NaN: not given
  poisson_.assign(n, NAN);
  restitution_.assign(n * n, 0.0);
  friction_.assign(n * n, 0.0);
  pair_given_.assign(n * n, 0);
  pairs_.assign(n * n, TypePair{nullptr, 0.0, 0.0, 0.0});
}

void PairDemContact::settings(int narg, char **arg) {
  demcontact::host::Settings s;
  double speed = 10.0;
  for (int k = 0; k < narg; k += 2) {
    const std::string key = arg[k];
    if (k + 1 >= narg) error->all(FLERR, std::string(WHO) + ": keyword " + key + " needs a value");
    if (!demcontact_lammps::law_keyword(error, WHO, key, arg[k + 1], s, speed))
      error->all(FLERR, std::string(WHO) + ": unknown keyword " + key + " (allowed: " +
                            demcontact_lammps::law_keywords() + ")");
  }
  demcontact_lammps::check_law(error, WHO, s, speed);
  law_ = s;
  max_impact_speed_ = speed;
  free_laws();
}

void PairDemContact::coeff(int narg, char **arg) {
  if (narg < 2) error->all(FLERR, std::string(WHO) + ": pair_coeff needs I J");
  if (!allocated) allocate();
  grow(atom->ntypes);
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  double young = NAN, poisson = NAN, e = 0.0, mu = -1.0;
  for (int k = 2; k < narg; k += 2) {
    const std::string key = arg[k];
    if (k + 1 >= narg) error->all(FLERR, std::string(WHO) + ": pair_coeff keyword " + key + " needs a value");
    const double x = demcontact_lammps::number(error, "pair_style demcontact: pair_coeff", key, arg[k + 1]);
    if (key == "youngs_modulus") young = x;
    else if (key == "poisson_ratio") poisson = x;
    else if (key == "restitution") e = x;
    else if (key == "friction") mu = x;
    else
      error->all(FLERR, std::string(WHO) + ": unknown pair_coeff keyword " + key +
                            " (allowed: youngs_modulus, poisson_ratio, restitution, friction)");
  }
  std::string why;
  if (e != 0.0 && !demcontact::host::check_restitution(e, "restitution", why))
    error->all(FLERR, std::string(WHO) + ": pair_coeff " + why);
  // each value against its range in the core's table, at its own line
  const std::pair<demcontact::host::Parameter, double> given[] = {
      std::make_pair(demcontact::host::YOUNG, young), std::make_pair(demcontact::host::POISSON, poisson),
      std::make_pair(demcontact::host::FRICTION, mu == -1.0 ? NAN : mu)};
  for (const auto &g : given)
    if (!std::isnan(g.second) && !demcontact::host::check_parameter(g.first, g.second, names(), why))
      error->all(FLERR, std::string(WHO) + ": pair_coeff " + why);
  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      for (int t : {i, j}) {
        if (!std::isnan(young)) young_[t] = young;
        if (!std::isnan(poisson)) poisson_[t] = poisson;
      }
      if (e != 0.0) restitution_[index(i, j)] = restitution_[index(j, i)] = e;
      if (mu != -1.0) friction_[index(i, j)] = friction_[index(j, i)] = mu + 0.0;
      if (e != 0.0 || mu != -1.0) pair_given_[index(i, j)] = pair_given_[index(j, i)] = 1;
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients");
  free_laws();
}

void PairDemContact::init_style() {
  PairGranHookeHistory::init_style();
  std::string why;
  if (!demcontact::host::check_time_step_value(update->dt, "timestep", why))
    error->all(FLERR, std::string(WHO) + ": " + why);
  // compute pair/local reads single() at the end of a step: keep the forces
  // applied in it (what LAMMPS's own granular styles recompute from the
  // velocities of the step's end instead)
  record_ = false;
  for (int k = 0; k < modify->ncompute; k++)
    if (std::strcmp(modify->compute[k]->style, "pair/local") == 0) record_ = true;
  record_stale_ = true;
  // LAMMPS's own granular wall fixes compute their contacts with their
  // built-in models, not this law
  if (!warned_walls_) {
    for (int k = 0; k < modify->nfix; k++) {
      const char *style = modify->fix[k]->style;
      if (std::strcmp(style, "wall/gran") != 0 && std::strcmp(style, "wall/gran/region") != 0) continue;
      warned_walls_ = true;
      if (comm->me == 0)
        error->warning(FLERR, demcontact_lammps::two_laws_message(
                                  WHO,
                                  fmt::format("fix {} ({}) computes its wall contacts with LAMMPS's own granular "
                                              "model",
                                              modify->fix[k]->id, style),
                                  "fix wall/gran/demcontact for the walls"));
    }
  }
  deep_.reset();
  if (modify->find_fix(RUN_FIX) < 0) modify->add_fix(fmt::format("{} all {}", RUN_FIX, RUN_FIX));
}

void PairDemContact::build_law(int i, int j) {
  double e = restitution_[index(i, j)], mu = friction_[index(i, j)];
  if (!pair_given_[index(i, j)] || e == 0.0) {
    const double ei = restitution_[index(i, i)], ej = restitution_[index(j, j)];
    if (ei == 0.0 || ej == 0.0)
      error->all(FLERR, fmt::format("{}: atom types {} and {} have no restitution (pair_coeff {} {} "
                                    "restitution e)", WHO, i, j, i, j));
    e = demcontact::host::mixed_restitution(ei, ej);
  }
  if (!pair_given_[index(i, j)]) mu = MIN(friction_[index(i, i)], friction_[index(j, j)]);
  demcontact::host::Settings s = law_;
  s.restitution = e;
  if (mu > 0.0) s.friction = mu;  // 0: the named spring stays, capped at 0
  s.max_impact_speed = max_impact_speed_;
  std::string why;
  const demcontact::host::Names n = names(update->unit_style);
  dc_law *law = demcontact::host::make_law(s, n, why);
  if (!law) error->all(FLERR, fmt::format("{}: atom types {} {}: {}", WHO, i, j, why));
  // Young's modulus and Poisson's ratio where the law reads them (the
  // Hertz-family springs, the Mindlin tangential spring)
  dc_pair p;
  if (!demcontact::host::pair_of_bodies(law, demcontact::host::body_values(young_[i], poisson_[i]),
                                        demcontact::host::body_values(young_[j], poisson_[j]), p, n,
                                        fmt::format("atom types {} and {}", i, j), why)) {
    dc_law_free(law);
    error->all(FLERR, fmt::format("{}: atom types {} {}: {}", WHO, i, j, why));
  }
  // the law is held by (i, j), i <= j, only (evaluate reads that entry)
  dc_law_free(pairs_[index(i, j)].law);
  pairs_[index(i, j)] = TypePair{law, p.effective_young, p.effective_shear, p.friction};
}

double PairDemContact::init_one(int i, int j) {
  const double cutoff = PairGranHookeHistory::init_one(i, j);
  grow(atom->ntypes);
  if (!pairs_[index(MIN(i, j), MAX(i, j))].law) build_law(MIN(i, j), MAX(i, j));
  if (i == atom->ntypes && j == atom->ntypes) check_timestep();
  return cutoff;
}

// The stable step of every type pair at max_impact_speed, for the smallest
// atoms of each type present now (the host layer's check, as in LIGGGHTS).
void PairDemContact::check_timestep() {
  const int nt = atom->ntypes;
  std::vector<double> rmin(nt + 1, INFINITY), mmin(nt + 1, INFINITY), all_r(nt + 1), all_m(nt + 1);
  for (int k = 0; k < atom->nlocal; k++) {
    const int t = atom->type[k];
    rmin[t] = MIN(rmin[t], atom->radius[k]);
    mmin[t] = MIN(mmin[t], atom->rmass[k]);
  }
  MPI_Allreduce(rmin.data(), all_r.data(), nt + 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(mmin.data(), all_m.data(), nt + 1, MPI_DOUBLE, MPI_MIN, world);
  for (int i = 1; i <= nt; i++) {
    for (int j = i; j <= nt; j++) {
      if (std::isinf(all_r[i]) || std::isinf(all_r[j])) continue;
      const TypePair &tp = pairs_[index(i, j)];
      dc_pair p;
      p.effective_mass = demcontact::host::effective_mass(all_m[i], all_m[j]);
      p.effective_radius = demcontact::host::effective_radius(all_r[i], all_r[j]);
      p.effective_young = tp.young;
      p.effective_shear = tp.shear;
      p.friction = tp.friction;
      std::string why;
      if (!demcontact::host::check_timestep(tp.law, p, max_impact_speed_, update->dt, "timestep",
                                            fmt::format("contacts between atom types {} and {}", i, j),
                                            names(update->unit_style), why))
        error->all(FLERR, std::string(WHO) + ": " + why);
    }
  }
}

void PairDemContact::report(int i, int j, const dc_pair &pair, const dc_contact &c, const char *message) {
  error->one(FLERR, fmt::format("{}: contact of atoms {} and {} (overlap {}, m* {}, R* {}): {}", WHO,
                                atom->tag[i], atom->tag[j], c.overlap, pair.effective_mass,
                                pair.effective_radius, message));
}

// The contact of i and j (touching: the caller checked; x_i - x_j = d, |d|^2
// = rsq), into `out`; the state is advanced only when `advance`. `lever`:
// the distances of the contact point from the centres of i and j. Inlined
// into compute's loop, where the outputs stay in registers (out of line, the
// lever arms cost a store and a load each per contact: +1 % of the pair
// style's instructions, measured).
__attribute__((always_inline)) inline dc_status PairDemContact::evaluate(int i, int j, const double d[3], double rsq, double *state, bool advance,
                                   dc_force &out, dc_pair &pair, dc_contact &c, double lever[2], dc_error *err) {
  double **v = atom->v, **omega = atom->omega;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *mask = atom->mask, *type = atom->type;
  const double dx = d[0], dy = d[1], dz = d[2];
  const double r = std::sqrt(rsq), rinv = 1.0 / r;
  const double radi = radius[i], radj = radius[j];
  const double delta = radi + radj - r;
  const double nx = dx * rinv, ny = dy * rinv, nz = dz * rinv;
  // contact point in the middle of the overlap (LIGGGHTS's convention)
  const double cri = radi - 0.5 * delta, crj = radj - 0.5 * delta;
  lever[0] = cri;
  lever[1] = crj;
  // v_i - v_j at the contact point: v_i + w_i x (-cri n) - v_j - w_j x (crj n)
  const double wx = cri * omega[i][0] + crj * omega[j][0];
  const double wy = cri * omega[i][1] + crj * omega[j][1];
  const double wz = cri * omega[i][2] + crj * omega[j][2];
  c.overlap = delta;
  c.normal[0] = nx;
  c.normal[1] = ny;
  c.normal[2] = nz;
  c.relative_velocity[0] = v[i][0] - v[j][0] - (wy * nz - wz * ny);
  c.relative_velocity[1] = v[i][1] - v[j][1] - (wz * nx - wx * nz);
  c.relative_velocity[2] = v[i][2] - v[j][2] - (wx * ny - wy * nx);
  c.dt = update->dt;

  double mi = rmass[i], mj = rmass[j];
  if (fix_rigid) {
    if (mass_rigid[i] > 0.0) mi = mass_rigid[i];
    if (mass_rigid[j] > 0.0) mj = mass_rigid[j];
  }
  double meff = mi * mj / (mi + mj);
  if (mask[i] & freeze_group_bit) meff = mj;
  if (mask[j] & freeze_group_bit) meff = mi;
  const int ti = type[i], tj = type[j];
  const TypePair &tp = pairs_[index(MIN(ti, tj), MAX(ti, tj))];
  pair.effective_mass = meff;
  pair.effective_radius = radi * radj / (radi + radj);
  pair.effective_young = tp.young;
  pair.effective_shear = tp.shear;
  pair.friction = tp.friction;
  if (advance) return dc_law_evaluate(tp.law, &pair, &c, reinterpret_cast<dc_contact_state *>(state), &out, err);
  dc_contact_state copy;
  std::memcpy(&copy, state, sizeof(copy));
  return dc_law_evaluate(tp.law, &pair, &c, &copy, &out, err);
}

void PairDemContact::compute(int eflag, int vflag) {
  ev_init(eflag, vflag);
  // setup-time force calls do not advance the contact state
  const bool advance = !update->setupflag;

  if (fix_rigid && neighbor->ago == 0) {
    int tmp;
    int *body = (int *) fix_rigid->extract("body", tmp);
    double *mass_body = (double *) fix_rigid->extract("masstotal", tmp);
    if (atom->nmax > nmax) {
      memory->destroy(mass_rigid);
      nmax = atom->nmax;
      memory->create(mass_rigid, nmax, "pair:mass_rigid");
    }
    for (int i = 0; i < atom->nlocal; i++) mass_rigid[i] = body[i] >= 0 ? mass_body[body[i]] : 0.0;
    comm->forward_comm_pair(this);
  }

  double **x = atom->x, **f = atom->f, **torque = atom->torque;
  const double *radius = atom->radius;
  const int nlocal = atom->nlocal, newton_pair = force->newton_pair;
  const int inum = list->inum;
  int *ilist = list->ilist, *numneigh = list->numneigh, **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firststate = fix_history->firstvalue;
  if (record_ && (neighbor->ago == 0 || record_stale_)) index_records();
  // this step's record of the applied forces (null: none kept); a local, so
  // that the loop tests a register, not a member reloaded after every call
  dc_force *const records = record_ ? records_.data() : nullptr;
  const int *const record_at = record_at_.data();

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    int *touch = firsttouch[i];
    double *allstate = firststate[i];
    int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double radsum = radius[i] + radius[j];
      double *state = &allstate[size_history * jj];
      if (rsq >= radsum * radsum) {
        touch[jj] = 0;
        for (int k = 0; k < size_history; k++) state[k] = 0.0;
        continue;
      }
      const bool fresh = !touch[jj];
      touch[jj] = 1;
      dc_force out;
      dc_pair pair;
      dc_contact c;
      dc_error err;
      double lever[2];
      const double d[3] = {dx, dy, dz};
      if (evaluate(i, j, d, rsq, state, advance, out, pair, c, lever, &err) != DC_OK)
        report(i, j, pair, c, err.message);
      if (__builtin_expect(c.overlap >= pair.effective_radius, 0))
        deep_contact(i, j, c.overlap, pair.effective_radius);
      if (__builtin_expect(fresh && !warned_impact_, 0)) check_impact(i, j, c);
      if (records) records[record_at[i] + jj] = out;
      double tor[3];
      demcontact::host::normal_cross_tangential(c.normal, out.tangential_force, tor);
      const double cri = lever[0], crj = lever[1];
      f[i][0] += out.force[0];
      f[i][1] += out.force[1];
      f[i][2] += out.force[2];
      torque[i][0] -= cri * tor[0];
      torque[i][1] -= cri * tor[1];
      torque[i][2] -= cri * tor[2];
      if (newton_pair || j < nlocal) {
        f[j][0] -= out.force[0];
        f[j][1] -= out.force[1];
        f[j][2] -= out.force[2];
        torque[j][0] -= crj * tor[0];
        torque[j][1] -= crj * tor[1];
        torque[j][2] -= crj * tor[2];
      }
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, out.force[0], out.force[1], out.force[2], dx, dy, dz);
    }
  }
}

// Slot k of atom i's neighbours is records_[record_at_[i] + k].
void PairDemContact::index_records() {
  if (static_cast<int>(record_at_.size()) < atom->nmax) record_at_.resize(atom->nmax);
  int total = 0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    record_at_[i] = total;
    total += list->numneigh[i];
  }
  records_.resize(total);
  record_stale_ = false;
}

// The force of the contact of i and j: with a compute pair/local (whose
// calls come at the end of a step, after the velocities have moved on), the
// one applied at the step's force call; otherwise evaluated now, from the
// contact's state, without advancing it. LAMMPS's convention: fforce is the
// normal force over r (pair/local's fx = dx fforce is the normal part);
// svector: p1-p3 tangential force on i, p4 its magnitude, p5 normal force,
// p6 overlap, p7-p9 unit normal (j to i), p10 DC_FLAG_* bits.
double PairDemContact::single(int i, int j, int, int, double rsq, double, double, double &fforce) {
  const double radsum = atom->radius[i] + atom->radius[j];
  for (int m = 0; m < single_extra; m++) svector[m] = 0.0;
  fforce = 0.0;
  if (rsq >= radsum * radsum) return 0.0;
  // this contact's slot: find j in i's neighbours
  const int jnum = list->numneigh[i];
  int *jlist = list->firstneigh[i];
  int slot = -1;
  for (int jj = 0; jj < jnum; jj++)
    if ((jlist[jj] & NEIGHMASK) == j) slot = jj;
  double zero[DC_CONTACT_STATE_DOUBLES] = {0.0};
  double *state = slot >= 0 ? &fix_history->firstvalue[i][size_history * slot] : zero;
  dc_force out;
  dc_pair pair;
  dc_contact c;
  dc_error err;
  double lever[2];
  double **x = atom->x;
  const double d[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
  if (evaluate(i, j, d, rsq, state, false, out, pair, c, lever, &err) != DC_OK) return 0.0;
  if (record_ && !record_stale_ && slot >= 0) out = records_[record_at_[i] + slot];
  fforce = out.normal_force / std::sqrt(rsq);
  svector[0] = out.tangential_force[0];
  svector[1] = out.tangential_force[1];
  svector[2] = out.tangential_force[2];
  svector[3] = std::sqrt(out.tangential_force[0] * out.tangential_force[0] +
                         out.tangential_force[1] * out.tangential_force[1] +
                         out.tangential_force[2] * out.tangential_force[2]);
  svector[4] = out.normal_force;
  svector[5] = c.overlap;
  svector[6] = c.normal[0];
  svector[7] = c.normal[1];
  svector[8] = c.normal[2];
  svector[9] = static_cast<double>(out.flags);
  return 0.0;
}

// ---- data files: the pair coefficients as pair_coeff words ------------------

// The pair_coeff keywords of (i, j), i <= j, that recreate its settings:
// E and nu on the diagonal (they belong to the atom type), e and mu where
// the pair has its own. Printed with 17 digits, so that they read back
// exactly.
std::string PairDemContact::coeff_words(int i, int j) const {
  std::string w;
  const auto add = [&w](const char *key, double v) { w += fmt::format(" {} {:.17g}", key, v); };
  if (i == j && !std::isnan(young_[i])) add("youngs_modulus", young_[i]);
  if (i == j && !std::isnan(poisson_[i])) add("poisson_ratio", poisson_[i]);
  if (pair_given_[index(i, j)]) {
    if (restitution_[index(i, j)] != 0.0) add("restitution", restitution_[index(i, j)]);
    add("friction", friction_[index(i, j)]);
  }
  return w;
}

// write_data (pair ii): per type; read_data gives coeff() "i i words". A
// type pair with its own e or mu needs `write_data ... pair ij`.
void PairDemContact::write_data(FILE *fp) {
  for (int i = 1; i <= atom->ntypes; i++) fmt::print(fp, "{}{}\n", i, coeff_words(i, i));
}

// write_data ... pair ij: every type pair, i <= j.
void PairDemContact::write_data_all(FILE *fp) {
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) fmt::print(fp, "{} {}{}\n", i, j, coeff_words(i, j));
}

// ---- restart: the deck's settings, so that read_restart continues the run --

void PairDemContact::write_restart_settings(FILE *fp) {
  // a tangential model the deck did not name: -1 (the core's rule chooses)
  const int ints[4] = {law_.normal_model, law_.separation, law_.tangential_named ? law_.tangential_model : -1,
                       law_.integration};
  const double reals[5] = {law_.normal_stiffness, law_.reference_speed, law_.tangential_stiffness,
                           law_.tangential_damping_ratio, max_impact_speed_};
  fwrite(ints, sizeof(int), 4, fp);
  fwrite(reals, sizeof(double), 5, fp);
}

void PairDemContact::read_restart_settings(FILE *fp) {
  int ints[4];
  double reals[5];
  if (comm->me == 0) {
    utils::sfread(FLERR, ints, sizeof(int), 4, fp, nullptr, error);
    utils::sfread(FLERR, reals, sizeof(double), 5, fp, nullptr, error);
  }
  MPI_Bcast(ints, 4, MPI_INT, 0, world);
  MPI_Bcast(reals, 5, MPI_DOUBLE, 0, world);
  law_.normal_model = ints[0];
  law_.separation = ints[1];
  law_.tangential_named = ints[2] >= 0;
  law_.tangential_model = ints[2] >= 0 ? ints[2] : DC_TANGENTIAL_NONE;
  law_.integration = ints[3];
  law_.normal_stiffness = reals[0];
  law_.reference_speed = reals[1];
  law_.tangential_stiffness = reals[2];
  law_.tangential_damping_ratio = reals[3];
  max_impact_speed_ = reals[4];
}

void PairDemContact::write_restart(FILE *fp) {
  write_restart_settings(fp);
  const int n = atom->ntypes;
  fwrite(&young_[1], sizeof(double), n, fp);
  fwrite(&poisson_[1], sizeof(double), n, fp);
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      const double v[3] = {restitution_[index(i, j)], friction_[index(i, j)],
                           static_cast<double>(pair_given_[index(i, j)])};
      fwrite(v, sizeof(double), 3, fp);
    }
}

void PairDemContact::read_restart(FILE *fp) {
  read_restart_settings(fp);
  allocate();
  grow(atom->ntypes);
  const int n = atom->ntypes;
  if (comm->me == 0) {
    utils::sfread(FLERR, &young_[1], sizeof(double), n, fp, nullptr, error);
    utils::sfread(FLERR, &poisson_[1], sizeof(double), n, fp, nullptr, error);
  }
  MPI_Bcast(&young_[1], n, MPI_DOUBLE, 0, world);
  MPI_Bcast(&poisson_[1], n, MPI_DOUBLE, 0, world);
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      double v[3];
      if (comm->me == 0) {
        utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
        utils::sfread(FLERR, v, sizeof(double), 3, fp, nullptr, error);
      }
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      MPI_Bcast(v, 3, MPI_DOUBLE, 0, world);
      restitution_[index(i, j)] = restitution_[index(j, i)] = v[0];
      friction_[index(i, j)] = friction_[index(j, i)] = v[1];
      pair_given_[index(i, j)] = pair_given_[index(j, i)] = v[2] != 0.0;
    }
}
