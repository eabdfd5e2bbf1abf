/*
 * fix_insert_stream_predefined.h - compilable stand-in for the incomplete
 * header of Debian's libliggghts-dev 3.8.0 (which names FixInsertStream
 * without including it and lacks has_inserted()). The fix is not part of
 * LIGGGHTS-PUBLIC: pair_gran_base.h only looks for instances of style
 * "insert/stream/predefined", of which the library has none, so these
 * members are never called. Used only through the include directory that
 * liggghts-plugin/build.rs generates.
 *
 * Licence: GPL-2.0-or-later, as LIGGGHTS, whose headers this file includes
 * (the liggghts-plugin/ package; the core it calls is MIT OR Apache-2.0).
 */
#ifndef DEMCONTACT_FIX_INSERT_STREAM_PREDEFINED_H
#define DEMCONTACT_FIX_INSERT_STREAM_PREDEFINED_H
#include "fix_insert_stream.h"
namespace LAMMPS_NS {
class FixInsertStreamPredefined : public FixInsertStream {
 public:
  bool has_inserted() const { return false; }
  void copy_history(const int, const int, double *const) const {}
};
}  // namespace LAMMPS_NS
#endif
