/*
 * registration.cpp - adds "model demcontact" to LIGGGHTS 3.8's granular
 * factories, the same tables the built-in models are registered in
 * (granular_styles.h): ContactModels::Factory (keyword -> model id),
 * PairStyles::Factory ("gran", style hash -> pair implementation) and
 * Walls::Factory ("gran", style hash -> wall implementation).
 *
 * Licence: GPL-2.0-or-later, as LIGGGHTS, whose headers this file includes
 * (the liggghts-plugin/ package; the core it calls is MIT OR Apache-2.0).
 */
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "fix_wall_gran_base.h"
#include "normal_model_demcontact.h"
#include "pair_gran_base.h"

#include "demcontact_liggghts.h"

using namespace LIGGGHTS;
using namespace LIGGGHTS::ContactModels;

/* The registration; exported from libdemcontact_liggghts.so as
   demcontact_liggghts_register() by liggghts-plugin/lib.rs. */
extern "C" int demcontact_liggghts_register_impl(void);

namespace {

/* The combinations registered: `model demcontact` with LIGGGHTS's own
   cohesion and rolling-friction models, which add their force and torque on
   top of ours (normal_model_demcontact.h, ContactModel), and the default
   surface model. Every other combination gets a creator that stops with the
   deck's words (`unsupported`). */
const int supported_tangential[] = {TANGENTIAL_OFF, TANGENTIAL_HISTORY};
const int supported_cohesion[] = {COHESION_OFF, COHESION_SJKR, COHESION_SJKR2};
const int supported_rolling[] = {ROLLING_OFF, ROLLING_CDT, ROLLING_EPSD, ROLLING_EPSD2, ROLLING_EPSD3};
const int supported_surface[] = {SURFACE_DEFAULT};

template <int TANGENTIAL, int COHESION, int ROLLING>
struct Styles {
  typedef GranStyle<DEMCONTACT, TANGENTIAL, COHESION, ROLLING, SURFACE_DEFAULT> Style;
  typedef ContactModel<Style> CModel;
  static PairStyles::IGranularPairStyle *pair(LAMMPS *lmp, PairGran *parent, const int64_t hash) {
    return new PairStyles::Granular<CModel>(lmp, parent, hash);
  }
  static Walls::IGranularWall *wall(LAMMPS *lmp, FixWallGran *parent, const int64_t hash) {
    return new Walls::Granular<CModel>(lmp, parent, hash);
  }
};

struct Creators {
  PairStyles::IGranularPairStyle *(*pair)(LAMMPS *, PairGran *, const int64_t);
  Walls::IGranularWall *(*wall)(LAMMPS *, FixWallGran *, const int64_t);
};

template <int T, int C, int R>
Creators creators() {
  Creators c = {&Styles<T, C, R>::pair, &Styles<T, C, R>::wall};
  return c;
}

// The creators of a supported combination (false for any other).
template <int T, int C>
bool with_rolling(int r, Creators &out) {
  switch (r) {
    case ROLLING_OFF: out = creators<T, C, ROLLING_OFF>(); return true;
    case ROLLING_CDT: out = creators<T, C, ROLLING_CDT>(); return true;
    case ROLLING_EPSD: out = creators<T, C, ROLLING_EPSD>(); return true;
    case ROLLING_EPSD3: out = creators<T, C, ROLLING_EPSD3>(); return true;
    case ROLLING_EPSD2:
      // epsd2's rolling stiffness is the tangential one (sidata.kt), which a
      // frictionless law does not have
      if (T != TANGENTIAL_HISTORY) return false;
      out = creators<TANGENTIAL_HISTORY, C, ROLLING_EPSD2>();
      return true;
  }
  return false;
}

template <int T>
bool with_cohesion(int c, int r, Creators &out) {
  switch (c) {
    case COHESION_OFF: return with_rolling<T, COHESION_OFF>(r, out);
    case COHESION_SJKR: return with_rolling<T, COHESION_SJKR>(r, out);
    case COHESION_SJKR2: return with_rolling<T, COHESION_SJKR2>(r, out);
  }
  return false;
}

bool supported(int t, int c, int r, int s, Creators &out) {
  if (s != SURFACE_DEFAULT) return false;
  if (t == TANGENTIAL_OFF) return with_cohesion<TANGENTIAL_OFF>(c, r, out);
  if (t == TANGENTIAL_HISTORY) return with_cohesion<TANGENTIAL_HISTORY>(c, r, out);
  return false;
}

// LIGGGHTS's keywords of its models, by id (the style lists of the
// installed headers, as the library's own tables).
struct Named {
  int id;
  const char *name;
};
#define DC_STR(x) #x
const Named tangential_names[] = {
    {TANGENTIAL_OFF, "off"},
#define TANGENTIAL_MODEL(identifier, str, constant) {constant, DC_STR(str)},
#include "style_tangential_model.h"
#undef TANGENTIAL_MODEL
};
const Named cohesion_names[] = {
    {COHESION_OFF, "off"},
#define COHESION_MODEL(identifier, str, constant) {constant, DC_STR(str)},
#include "style_cohesion_model.h"
#undef COHESION_MODEL
};
const Named rolling_names[] = {
    {ROLLING_OFF, "off"},
#define ROLLING_MODEL(identifier, str, constant) {constant, DC_STR(str)},
#include "style_rolling_model.h"
#undef ROLLING_MODEL
};
const Named surface_names[] = {
#define SURFACE_MODEL(identifier, str, constant) {constant, DC_STR(str)},
#include "style_surface_model.h"
#undef SURFACE_MODEL
};
#undef DC_STR

template <size_t N>
size_t count(const Named (&)[N]) {
  return N;
}
template <size_t N>
size_t count(const int (&)[N]) {
  return N;
}

template <size_t N>
std::string name_of(const Named (&table)[N], int id) {
  for (size_t k = 0; k < N; ++k)
    if (table[k].id == id) return table[k].name;
  char buf[32];
  snprintf(buf, sizeof(buf), "(id %d)", id);
  return buf;
}

template <size_t N, size_t M>
std::vector<std::string> names_of(const Named (&table)[N], const int (&ids)[M]) {
  std::vector<std::string> v;
  for (size_t k = 0; k < M; ++k) v.push_back(name_of(table, ids[k]));
  return v;
}

template <size_t M>
bool contains(const int (&ids)[M], int id) {
  for (size_t k = 0; k < M; ++k)
    if (ids[k] == id) return true;
  return false;
}

/* Why the combination of `hash` is refused, in the deck's words: the first
   of its models that `model demcontact` does not combine with. */
std::string unsupported(const int64_t hash) {
  const int t = int((hash >> 6) & 63), c = int((hash >> 12) & 63), r = int((hash >> 18) & 63),
            s = int((hash >> 24) & 63);
  const std::string ours = "model demcontact";
  if (!contains(supported_tangential, t))
    return demcontact::host::not_supported(
        "tangential", name_of(tangential_names, t), ours, names_of(tangential_names, supported_tangential),
        "'tangential history' is demcontact's own Mindlin spring with Coulomb slider");
  if (!contains(supported_cohesion, c))
    return demcontact::host::not_supported("cohesion", name_of(cohesion_names, c), ours,
                                           names_of(cohesion_names, supported_cohesion));
  if (!contains(supported_rolling, r))
    return demcontact::host::not_supported("rolling_friction", name_of(rolling_names, r), ours,
                                           names_of(rolling_names, supported_rolling));
  if (!contains(supported_surface, s))
    return demcontact::host::not_supported("surface", name_of(surface_names, s), ours,
                                           names_of(surface_names, supported_surface));
  if (r == ROLLING_EPSD2 && t != TANGENTIAL_HISTORY)
    return "rolling_friction epsd2 is not supported with model demcontact without 'tangential history' "
           "(its rolling stiffness is the tangential stiffness, which a frictionless contact does not "
           "have; cdt, epsd and epsd3 work without it)";
  return "this combination is not supported";  // not reached: every refusal is named above
}

void reject(LAMMPS *lmp, const int64_t hash, const char *where) {
  const std::string why = std::string(where) + " model demcontact: " + unsupported(hash);
  lmp->error->all(FLERR, why.c_str());
}

PairStyles::IGranularPairStyle *reject_pair(LAMMPS *lmp, PairGran *, const int64_t hash) {
  reject(lmp, hash, "pair_style gran");
  return NULL;
}

Walls::IGranularWall *reject_wall(LAMMPS *lmp, FixWallGran *, const int64_t hash) {
  reject(lmp, hash, "fix wall/gran");
  return NULL;
}

int register_once() {
  // The id must be free: a clash would silently replace a built-in model.
  ContactModels::Factory &models = ContactModels::Factory::instance();
  PairStyles::Factory &pairs = PairStyles::Factory::instance();
  Walls::Factory &walls = Walls::Factory::instance();
  models.addNormalModel("demcontact", DEMCONTACT);

  for (size_t t = 0; t < count(tangential_names); ++t)
    for (size_t c = 0; c < count(cohesion_names); ++c)
      for (size_t r = 0; r < count(rolling_names); ++r)
        for (size_t s = 0; s < count(surface_names); ++s) {
          const int ti = tangential_names[t].id, ci = cohesion_names[c].id, ri = rolling_names[r].id,
                    si = surface_names[s].id;
          const int64_t hash = Utils::generate_gran_hashcode(DEMCONTACT, ti, ci, ri, si);
          Creators k;
          if (supported(ti, ci, ri, si, k)) {
            pairs.addStyle("gran", hash, k.pair);
            walls.addStyle("gran", hash, k.wall);
          } else {
            pairs.addStyle("gran", hash, &reject_pair);
            walls.addStyle("gran", hash, &reject_wall);
          }
        }
  return models.getNormalModelId("demcontact") == DEMCONTACT ? 0 : 1;
}

/* Loading the library registers the model, which is how the stock
   `liggghts` binary picks it up under LD_PRELOAD. LD_PRELOAD is left as it
   is: wrappers such as `mpirun` or `stdbuf` load the library too and must
   pass it on to the LIGGGHTS processes they start. The library links
   libliggghts, so processes that are not LIGGGHTS (OpenMPI's orted started
   by a singleton MPI_Init, mpirun itself) load it without unresolved
   symbols; registering there is harmless. */
__attribute__((constructor)) void demcontact_liggghts_load() { demcontact_liggghts_register_impl(); }

}  // namespace

extern "C" int demcontact_liggghts_register_impl(void) {
  static const int status = register_once();
  return status;
}
