// registration.cpp - how LAMMPS finds `pair_style demcontact`: the standard
// plugin entry `lammpsplugin_init` (for `plugin load` on builds with the
// PLUGIN package) and `demcontact_lammps_register_impl` for Debian's build,
// which has no PLUGIN package (the launcher and the deck-level python route
// call it). Both refuse a LAMMPS other than the one the shim was compiled
// against: the library's SONAME does not change between LAMMPS releases.

#include "error.h"
#include "force.h"
#include "lammps.h"
#include "lammpsplugin.h"
#include "version.h"

#include "fix_wall_gran_demcontact.h"
#include "modify.h"
#include "pair_demcontact.h"

#include <cstdio>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
Pair *create_pair(LAMMPS *lmp) { return new PairDemContact(lmp); }
Fix *create_wall(LAMMPS *lmp, int narg, char **arg) { return new FixWallGranDemContact(lmp, narg, arg); }
Fix *create_pair_run(LAMMPS *lmp, int narg, char **arg) { return new FixDemContactPairRun(lmp, narg, arg); }
}  // namespace

/// 0 on success; otherwise a message in `why` (size `n`).
extern "C" int demcontact_lammps_register_impl(void *handle, char *why, size_t n) {
  LAMMPS *lmp = static_cast<LAMMPS *>(handle);
  if (!lmp || !lmp->force || !lmp->force->pair_map || !lmp->modify || !lmp->modify->fix_map) {
    std::snprintf(why, n, "demcontact: not a LAMMPS instance (null, or not yet constructed)");
    return 1;
  }
  if (std::strcmp(lmp->version, LAMMPS_VERSION) != 0) {
    std::snprintf(why, n,
                  "demcontact: this plugin was built for LAMMPS \"%s\" but is loaded into LAMMPS \"%s\"; "
                  "rebuild it against the installed LAMMPS's headers",
                  LAMMPS_VERSION, lmp->version);
    return 2;
  }
  (*lmp->force->pair_map)["demcontact"] = &create_pair;
  (*lmp->modify->fix_map)["wall/gran/demcontact"] = &create_wall;
  (*lmp->modify->fix_map)["DEMCONTACT_PAIR_RUN"] = &create_pair_run;
  return 0;
}

extern "C" void lammpsplugin_init_impl(void *lmp, void *handle, void *regfunc) {
  char why[512];
  LAMMPS *l = static_cast<LAMMPS *>(lmp);
  if (l && std::strcmp(l->version, LAMMPS_VERSION) != 0) {
    demcontact_lammps_register_impl(lmp, why, sizeof(why));
    if (l->error) l->error->all(FLERR, why);
    return;
  }
  lammpsplugin_t plugin;
  std::memset(&plugin, 0, sizeof(plugin));
  plugin.version = LAMMPS_VERSION;
  plugin.style = "pair";
  plugin.name = "demcontact";
  plugin.info = "demcontact contact law (Zhang & Whiten 1996; Tsuji et al. 1992) as a granular pair style";
  plugin.author = "demcontact maintainers";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &create_pair;
  plugin.handle = handle;
  (*(lammpsplugin_regfunc) regfunc)(&plugin, lmp);
  plugin.style = "fix";
  plugin.name = "wall/gran/demcontact";
  plugin.info = "flat and cylindrical walls with the demcontact contact law";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &create_wall;
  (*(lammpsplugin_regfunc) regfunc)(&plugin, lmp);
  // the pair style's end-of-run hook (pair_demcontact.h)
  plugin.name = "DEMCONTACT_PAIR_RUN";
  plugin.info = "end-of-run warnings of pair_style demcontact (added by the pair style)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &create_pair_run;
  (*(lammpsplugin_regfunc) regfunc)(&plugin, lmp);
}
