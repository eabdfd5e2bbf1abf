// demcontact_validity.hpp - contacts outside every law's validity, counted by
// the host shims (LIGGGHTS, YADE, LAMMPS pair styles and wall fixes alike).
//
// Every normal law of the core assumes an overlap small against the
// effective radius R* (Hertz: delta << R*; the linear spring: bodies that do
// not pass through each other). A contact whose overlap reaches R* is outside
// that range in every law. Hosts do not refuse such contacts: their own laws
// push these pairs apart as well, and decks start from overlapping lattices.
// They count them and warn once per run with the count and the largest
// overlap / R*, so that a scene that left the law's range says so.
//
// Per contact: one compare, taken only for deep contacts (cold branch).
#ifndef DEMCONTACT_VALIDITY_HPP
#define DEMCONTACT_VALIDITY_HPP

#include <cstdio>
#include <string>

namespace demcontact {
namespace host {

/// Contact steps whose overlap reached R* in a run, and the largest
/// overlap / R* among them.
struct DeepOverlaps {
  unsigned long long count;
  double worst_ratio;
  DeepOverlaps() : count(0), worst_ratio(0.0) {}

  /// One contact step with `overlap` and effective radius `effective_radius`.
  inline void see(double overlap, double effective_radius) {
    if (__builtin_expect(overlap >= effective_radius, 0)) record(overlap / effective_radius);
  }
  void record(double ratio) {
    ++count;
    if (ratio > worst_ratio) worst_ratio = ratio;
  }
  /// Merge another tally (another thread's or rank's).
  void merge(unsigned long long n, double worst) {
    count += n;
    if (worst > worst_ratio) worst_ratio = worst;
  }
  void reset() {
    count = 0;
    worst_ratio = 0.0;
  }
  /// The warning of `who` ("pair_style demcontact") for this tally; empty
  /// when no contact left the range.
  std::string message(const std::string &who) const {
    if (count == 0) return std::string();
    char numbers[160];
    std::snprintf(numbers, sizeof numbers, "%llu contact step%s had an overlap of at least the effective radius R* "
                  "(largest overlap/R* = %.4g)", count, count == 1 ? "" : "s", worst_ratio);
    return who + ": " + numbers +
           ": outside the validity of every contact law (small overlaps, delta << R*); the forces there are the "
           "law's formula, not physics (check the time step, the stiffness and the initial packing)";
  }
};

}  // namespace host
}  // namespace demcontact

#endif  // DEMCONTACT_VALIDITY_HPP
