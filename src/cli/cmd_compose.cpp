// compose A B [C ...]: the product A B C, the rightmost applied first (the lecture's
// q'' = q' q is `compose q' q`).
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/driver.hpp"
#include "cli/errors.hpp"
#include "cli/explain.hpp"
#include "core/errors.hpp"
#include "core/pose.hpp"
#include "core/quaternion.hpp"

namespace orient::cli {

namespace {

struct ComposeOptions {
  CommonOptions common;
  Rep from = Rep::quat;
  Rep to = Rep::quat;  // default: the --from
  std::string left;       // a factor fixed on the left of every record's product
  std::string right;      // ... and on the right
};

// The number of values per factor for `n` values of `rep`: matrices may be 3x3 or 4x4.
std::size_t factor_size(Rep rep, std::size_t n, const Convention& conv) {
  for (std::size_t c : value_counts(rep, conv)) {
    if (n != 0 && n % c == 0) return c;
  }
  return 0;
}

int run_compose(const ComposeOptions& o, const std::vector<std::string>& args) {
  const Convention conv = o.common.convention();
  const Convention out_conv = o.common.output_convention();
  Notes fixed_notes;
  // (Plain rotations are poses without a translation: one product serves both.)
  auto fixed = [&](const std::string& flag, const std::string& text) -> std::optional<Pose> {
    if (text.empty()) return std::nullopt;
    const std::vector<double> v = parse_values(flag, text);
    try {
      return decode_pose(o.from, v, conv, fixed_notes);
    } catch (const InvalidValue& e) {
      throw UsageError(flag + ": " + e.what());
    }
  };
  const std::optional<Pose> left = fixed("--left", o.left);
  const std::optional<Pose> right = fixed("--right", o.right);
  const std::size_t fixed_count = (left ? 1U : 0U) + (right ? 1U : 0U);

  Flow m;
  m.accepts = [&](std::size_t n, bool) {
    const std::size_t size = factor_size(o.from, n, conv);
    return size != 0 && n / size + fixed_count >= 2;
  };
  m.expects = "2 or more rotations of " + describe_values(o.from, conv) +
              (fixed_count != 0 ? " (with --left/--right, 1 or more)" : "");
  const bool clean = o.common.cleans();
  m.map = [&](std::span<const double> in, std::vector<double>& out, Notes& notes) {
    thread_local std::vector<Pose> factors;  // (one record's, reused by each thread)
    const std::size_t size = factor_size(o.from, in.size(), conv);
    factors.clear();
    if (left) factors.push_back(*left);
    for (std::size_t at = 0; at < in.size(); at += size) {
      try {
        factors.push_back(decode_pose(o.from, in.subspan(at, size), conv, notes));
      } catch (const InvalidValue& e) {  // point at the value within the whole record
        rethrow_at(e, static_cast<int>(at));
      }
    }
    if (right) factors.push_back(*right);
    Pose t = factors.front();
    for (std::size_t k = 1; k < factors.size(); ++k) t = compose(t, factors[k]);
    t.q = normalize(t.q);
    if (conv.pose) {  // t = R1 (R2 (... t_n) + t2) + t1, each step traced (written())
      Traced x = Traced::input(factors.back().t);
      for (std::size_t k = factors.size() - 1; k-- > 0;) x = transform(factors[k], x);
      t.t = written(x, clean);
    }
    encode_pose(o.to, t, out_conv, out, notes);
  };
  // Named records: factors w1 x1 y1 z1 w2 ... (the most that are present), or, with
  // --left or --right, one factor under the plain names or nested {"quat": [...]}.
  const std::vector<io::Layout> single = rotation_layouts(o.from, o.to, conv, out_conv);
  constexpr int kMaxNamedFactors = 9;
  for (int k = kMaxNamedFactors; k >= 2; --k) {
    for (std::size_t count : value_counts(o.from, conv)) {
      std::vector<io::Family> names;
      for (int f = 1; f <= k; ++f) {
        for (io::Family& family : rotation_families(o.from, conv, count, std::to_string(f))) {
          names.push_back(std::move(family));
        }
      }
      m.layouts.push_back(io::Layout::flat(std::move(names), rotation_outs(o.to, out_conv, -1, -1)));
    }
  }
  if (fixed_count != 0) m.layouts.insert(m.layouts.end(), single.begin(), single.end());
  if (o.common.continuous) m.continuity.emplace(o.to, out_conv);
  m.scales = value_scales(o.to, out_conv, Scale{});  // (the translation cleaned by written())
  m.explain = [&](std::span<const double> v) {
    return explain_compose(o.from, o.to, {o.common, conv, out_conv}, v, factor_size(o.from, v.size(), conv), left, right);
  };
  return run_flow(o.common, args, m);
}

}  // namespace

void setup_compose(CLI::App& app, Context& ctx) {
  auto opts = std::make_shared<ComposeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compose", "Compose rotations: A B C is the product A*B*C, the rightmost applied first");
  cmd->allow_extras();
  add_rep_option(*cmd, "--from", opts->from, "Representation of the factors (default quat)");
  CLI::Option* to = add_rep_option(*cmd, "--to", opts->to,
                                   "Representation written (default: the --from)", true);
  cmd->add_option("--left", opts->left, "A factor applied last, on the left of every product")->type_name("VALUES");
  cmd->add_option("--right", opts->right, "A factor applied first, on the right of every product")
      ->type_name("VALUES");
  add_options(*cmd, opts->common, kRotationStream);
  cmd->footer(
      "Values: the factors one after another (two quaternions = 8 values). A rotation by q\n"
      "followed by q' is q'' = q' q: `orient compose q' q`.\n\nExample (i j = k):\n"
      "  $ orient compose 0 1 0 0  0 0 1 0\n"
      "  0 0 0 1\n");
  cmd->callback([cmd, opts, to, &ctx] {
    if (to->count() == 0) opts->to = opts->from;
    opts->common.explain = ctx.explain;
    ctx.status = run_compose(*opts, command_values(*cmd));
  });
}

}  // namespace orient::cli
