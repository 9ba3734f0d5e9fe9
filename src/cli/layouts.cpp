#include "cli/layouts.hpp"

#include <cctype>
#include <span>
#include <utility>

#include "cli/errors.hpp"
#include "io/fields.hpp"

namespace orient::cli {

namespace {

Convention rotation_of(const Convention& conv) {
  Convention c = conv;
  c.pose = false;
  return c;
}

// The names of a rotation of `rep` under `conv` (listed as `count` values), then the
// families tools give them: the forms of one io::Family.
std::vector<std::vector<std::string>> rotation_forms(Rep rep, const Convention& conv, std::size_t count,
                                                     const std::string& suffix) {
  std::vector<std::vector<std::string>> forms = {field_names(rep, conv, count)};
  if (!conv.pose || !info(rep).matrix) {
    for (std::vector<std::string>& f : field_families(rep, conv)) forms.push_back(std::move(f));
  }
  for (std::vector<std::string>& f : forms) {
    for (std::string& n : f) n += suffix;
  }
  return forms;
}

}  // namespace

std::vector<io::Family> rotation_families(Rep rep, const Convention& conv, std::size_t count, const std::string& suffix) {
  using Role = io::Family::Role;
  if (!conv.pose || info(rep).matrix) {  // a rotation, or a matrix pose's entries: one family
    return {io::Family{rotation_forms(rep, conv, count, suffix), Role::rotation}};
  }
  std::vector<std::vector<std::string>> position = position_families();
  for (std::vector<std::string>& f : position) {
    for (std::string& n : f) n += suffix;
  }
  return {io::Family{position, Role::position},
          io::Family{rotation_forms(rep, rotation_of(conv), count - 3, suffix), Role::rotation}};
}

std::vector<io::OutNames> rotation_outs(Rep to, const Convention& out_conv, int position_source, int rotation_source) {
  const std::size_t count = output_count(to, out_conv);
  if (!out_conv.pose || info(to).matrix || to == Rep::all) {
    return {io::OutNames{to == Rep::all ? std::vector<std::vector<std::string>>{field_names(to, out_conv, count)}
                                        : rotation_forms(to, out_conv, count, ""),
                         rotation_source}};
  }
  return {io::OutNames{position_families(), position_source},
          io::OutNames{rotation_forms(to, rotation_of(out_conv), count - 3, ""), rotation_source}};
}

std::vector<io::Layout> rotation_layouts(Rep from, Rep to, const Convention& conv,
                                         const Convention& out_conv) {
  const std::size_t out_count = output_count(to, out_conv);
  std::vector<io::Layout> layouts;
  const std::span<const std::size_t> counts = value_counts(from, conv);
  for (auto it = counts.rbegin(); it != counts.rend(); ++it) {
    std::vector<io::Family> in = rotation_families(from, conv, *it);
    const int rotation = static_cast<int>(in.size()) - 1, position = in.size() > 1 ? 0 : -1;
    layouts.push_back(io::Layout::flat(std::move(in), rotation_outs(to, out_conv, position, rotation)));
  }
  layouts.push_back(io::Layout::nested_member({std::string(rep_name(from))}, field_names(to, out_conv, out_count),
                                              std::string(rep_name(to)), nested_rows(to, out_conv)));
  if (to == Rep::all) {  // in JSON one member a representation, in text a labelled line
    const std::vector<io::Part> parts = all_parts(out_conv);
    for (io::Layout& l : layouts) l.parts = parts;
  }
  return layouts;
}

void refuse_rotation_field(const std::string& flag, const std::string& name, Rep rep, const Convention& conv) {
  auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  for (std::size_t count : value_counts(rep, conv)) {
    for (const io::Family& f : rotation_families(rep, conv, count)) {
      for (const std::vector<std::string>& form : f.forms) {
        for (const std::string& n : form) {
          if (lower(n) != lower(name)) continue;
          std::string names;
          for (const std::string& m : f.forms.front()) names += (names.empty() ? "" : " ") + m;
          throw UsageError(flag + " " + name + ": " + name + " is a field of the " +
                           (f.role == io::Family::Role::position ? "position" : "rotation") + " (" + names +
                           "), not of its own");
        }
      }
    }
  }
}

std::vector<io::Hint> rotation_hints(Rep from, const Convention& conv) {
  std::vector<io::Hint> hints;
  if (info(from).uses_order && !conv.xyz_angles && !conv.order.proper()) {
    Convention listed = rotation_of(conv);
    listed.xyz_angles = true;
    hints.push_back({io::Layout::flat({io::Family{{field_names(from, listed, 3)}, io::Family::Role::rotation}}, {}),
                     "x y z name the angles about x, y and z, which " + conv.order.name() +
                         " takes in another order: give --xyz-angles to read them so"});
  }
  return hints;
}

std::size_t nested_rows(Rep rep, const Convention& conv) {
  if (!info(rep).matrix) return 0;
  return conv.homogeneous || (conv.pose && conv.row_vectors) ? 4 : 3;
}

std::vector<io::Part> all_parts(const Convention& conv) {
  std::vector<io::Part> parts;
  if (conv.pose) parts.push_back({"translation", 3, 0, "translation (tx ty tz)"});
  Convention rotation = conv;  // each part is the rotation's alone
  rotation.pose = false;
  for (Rep rep : kAllParts) {
    const RepInfo& r = info(rep);
    parts.push_back({std::string(r.name), output_count(rep, rotation), nested_rows(rep, rotation), r.label(conv)});
  }
  return parts;
}

}  // namespace orient::cli
