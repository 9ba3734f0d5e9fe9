// The conventions of the tools people use, as values of Convention: the Euler sequence,
// how angles are listed and named, the quaternion order, the matrix layout and the frame.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/representation.hpp"

namespace orient {

/// One tool's conventions. What the tool has no notion of (Euler angles in glTF,
/// quaternions in OpenGL, a frame in scipy) is left unset and keeps the flags' value.
struct Preset {
  std::string_view name{};       // --preset NAME
  std::string_view tool{};       // the tool and the API it describes
  std::string_view order{};      // Euler sequence in orient's notation; empty: none
  bool xyz_angles = false;       // the tool lists angles x y z whatever the sequence
  bool rpy_names = false;        // and names them roll pitch yaw (about x, y, z)
  std::string_view listed_axes = "xyz";  // with xyz_angles, the axes in the listed order
  std::string_view negated_axes{};  // the axes whose angles the tool turns the other way
  std::optional<bool> scalar_last{}; // quaternion order; nullopt: no quaternions
  std::optional<bool> row_vectors{}; // matrix convention; nullopt: no matrices
  std::optional<bool> column_major{};// matrix listing
  std::string_view frame{};      // frame code; empty: the tool names none
  std::string_view angle_unit{};  // the tool's unit for angles (presets never set it)
  std::string_view source{};     // where the convention is confirmed
};

/// Every preset, in the order `orient presets` lists them.
std::span<const Preset> presets();

/// The preset called `name` (lower case), or nullptr.
const Preset* find_preset(std::string_view name);

/// `conv` with what `p` sets replaced.
void apply_preset(const Preset& p, Convention& conv);

/// "euler zxy listed x y z, quaternion x y z w, matrix row-major for column vectors,
/// frame RUF": what `p` sets, in the words of the flags.
std::string describe_preset(const Preset& p);

}  // namespace orient
