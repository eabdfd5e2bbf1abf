// run_warnings.h - the warnings `pair_style demcontact` and `fix
// wall/gran/demcontact` give while a deck runs (docs/lammps.md, Warnings):
// contacts whose overlap reached R* (once per run, every rank's, from the
// host layer's tally cpp/demcontact_validity.hpp), the first impact faster
// than max_impact_speed (once, in the words of the LIGGGHTS and YADE
// shims), and a deck whose particles and walls follow two laws (once, at
// init).

#ifndef DEMCONTACT_LAMMPS_RUN_WARNINGS_H
#define DEMCONTACT_LAMMPS_RUN_WARNINGS_H

#include "comm.h"
#include "error.h"
#include "lammps.h"
#include "update.h"

#include <mpi.h>

#include <cstdio>
#include <string>

#include "../cpp/demcontact_validity.hpp"

namespace demcontact_lammps {

/// At the end of a run (collective): the tally of every rank, warned by
/// rank 0 when a contact reached R*, then cleared for the next run.
inline void warn_deep_overlaps(LAMMPS_NS::LAMMPS *lmp, demcontact::host::DeepOverlaps &tally, const std::string &who) {
  unsigned long long count = 0;
  double worst = 0.0;
  MPI_Allreduce(&tally.count, &count, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, lmp->world);
  MPI_Allreduce(&tally.worst_ratio, &worst, 1, MPI_DOUBLE, MPI_MAX, lmp->world);
  demcontact::host::DeepOverlaps all;
  all.merge(count, worst);
  if (lmp->comm->me == 0 && all.count > 0) lmp->error->warning(FLERR, all.message(who));
  tally.reset();
}

/// The first impact faster than max_impact_speed, on the rank that sees it
/// (LAMMPS prints warnings of rank 0 only: another rank's goes to stderr).
inline void warn_impact(LAMMPS_NS::LAMMPS *lmp, const std::string &who, double speed, const std::string &what,
                        double max_impact_speed) {
  char b[512];
  std::snprintf(b, sizeof b,
                "%s: an impact at %g m/s (%s at step " BIGINT_FORMAT
                ") exceeds max_impact_speed = %g m/s, the speed the time-step check assumed; the time step may be "
                "unstable for it (raise max_impact_speed to have it checked; warned once)",
                who.c_str(), speed, what.c_str(), lmp->update->ntimestep, max_impact_speed);
  if (lmp->comm->me == 0)
    lmp->error->warning(FLERR, b);
  else
    std::fprintf(stderr, "WARNING: %s\n", b);
}

/// `who` computes one kind of contact with the demcontact law while `other`
/// computes the rest with another law; `use` is what gives them one law.
inline std::string two_laws_message(const std::string &who, const std::string &other, const std::string &use) {
  return who + ": " + other + ", not the demcontact law: the deck runs two contact laws (for one law, use " + use +
         ")";
}

}  // namespace demcontact_lammps

#endif
