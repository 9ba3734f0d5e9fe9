// The field vocabulary of the commands: the families of names a rotation (or pose) of a
// representation is read by, the names it is written with, the layouts of a record that
// holds one, and the names a flag would read otherwise (for messages). From core's table.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/representation.hpp"
#include "io/format.hpp"
#include "io/record.hpp"

namespace orient::cli {

/// The rows a matrix written as `rep` under `conv` is nested in JSON as: 3 or 4 (4x3 for
/// a pose's row vectors); 0 for other representations.
std::size_t nested_rows(Rep rep, const Convention& conv);

/// The parts of Rep::all written under `conv`: each representation's name, values, label.
std::vector<io::Part> all_parts(const Convention& conv);

/// The families of one rotation (or pose) of `rep` under `conv` listed as `count` values:
/// a pose's position (tx ty tz, and x y z, px py pz, pos_x... as tools name it), then the
/// rotation's names and the families tools give them; a matrix pose's entries are one.
/// `suffix` follows every name (compose's factors: w1 x1 y1 z1).
std::vector<io::Family> rotation_families(Rep rep, const Convention& conv, std::size_t count,
                                          const std::string& suffix = "");

/// The output names of one rotation (or pose) of `to` under `out_conv`: the position's
/// keep the prefix and spelling of the input's family `position_source`, the rotation's
/// those of `rotation_source` (-1: none, orient's own names).
std::vector<io::OutNames> rotation_outs(Rep to, const Convention& out_conv, int position_source,
                                        int rotation_source);

/// The layouts of a record holding one rotation of `from` under `conv` (flat names, and
/// nested {"<from>": [...]}) whose output is one rotation of `to` under `out_conv`.
std::vector<io::Layout> rotation_layouts(Rep from, Rep to, const Convention& conv,
                                         const Convention& out_conv);

/// Throws UsageError when `name`, given to `flag` for another field (a time, a weight),
/// is one of the names of a rotation (or pose) of `rep` under `conv`: it would take a
/// component as the time (interp --time-column w, mean --weights w).
void refuse_rotation_field(const std::string& flag, const std::string& name, Rep rep, const Convention& conv);

/// Names a flag would read as a rotation of `from` (x y z for the angles about x, y, z
/// without --xyz-angles), with the flag: for messages.
std::vector<io::Hint> rotation_hints(Rep from, const Convention& conv);

}  // namespace orient::cli
