// explain: the worked steps of a command, in the lecture's notation with the numbers
// substituted. `orient explain COMMAND ARGS` runs COMMAND itself with ARGS (its own options
// and values, parsed by its own parser); the command calls one of these for the steps, and
// then writes its output as it always does, so the last line is the command's output and
// every step is a step of its path (the listing of the values, the conversion, the frames).
#pragma once

#include <optional>
#include <span>
#include <string>

#include "cli/options.hpp"
#include "core/pose.hpp"
#include "core/representation.hpp"

namespace orient::cli {

/// The two sides of a command's conventions, and the options that set them (for naming
/// the flag or preset behind a step).
struct Sides {
  const CommonOptions& options;
  const Convention& in;
  const Convention& out;
};

/// convert and every <a>2<b>: `values` read as `from`, written as `to`.
std::string explain_conversion(Rep from, Rep to, const Sides& sides, std::span<const double> values);

/// inverse: the rotation (or pose) of `values`, undone.
std::string explain_inverse(Rep from, Rep to, const Sides& sides, std::span<const double> values);

/// compose: the factors of `values` (each `size` values), between the fixed --left and
/// --right factors when given, and their product.
std::string explain_compose(Rep from, Rep to, const Sides& sides, std::span<const double> values, std::size_t size,
                            const std::optional<Pose>& left, const std::optional<Pose>& right);

/// rotate: a rotation (or --by's, `by`) then a point.
std::string explain_rotate(Rep from, const Sides& sides, std::span<const double> values, const std::optional<Pose>& by);

/// interp between two rotations A B (the command line's keyframes at 0 and 1) at time t,
/// by `method` (slerp, nlerp, euler, step).
std::string explain_interp(Rep from, Rep to, const Sides& sides, std::span<const double> values, double t,
                           const std::string& method);

/// swing-twist: the rotation of `values` split about the unit `axis` (in the reference
/// frame) by core's swing_twist, each step's numbers; `twist_angle`: only the angle.
std::string explain_swing_twist(Rep from, Rep to, const Sides& sides, std::span<const double> values, const Vec3& axis,
                                bool twist_angle);

/// check: both rotations as quaternions and the angle between them (the verdict follows).
std::string explain_check(Rep expected, Rep given, const Sides& sides, std::span<const double> values,
                          std::size_t split);

}  // namespace orient::cli
