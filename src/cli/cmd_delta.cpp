// delta: the motion between records. Per pair of consecutive records the relative
// rotation R_i^-1 R_i+1 (local, in the body frame of record i, as evo's relative pose
// error takes it; --global: R_i+1 R_i^-1, in the world frame), with --pose the relative
// pose T_i^-1 T_i+1; or each record against the first (--reference first) or a given one.
// Written as a representation, as the angle turned (--to angle), or as the angular
// velocity (--to angular-velocity: the step's rotation vector over its time difference).
// Each output record is the later record's, its time and other fields kept.
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/driver.hpp"
#include "cli/errors.hpp"
#include "core/axis_angle.hpp"
#include "core/errors.hpp"
#include "core/pose.hpp"
#include "core/quaternion.hpp"
#include "core/times.hpp"
#include "io/number.hpp"
#include "io/text.hpp"

namespace orient::cli {

namespace {

struct DeltaOptions {
  CommonOptions common;
  Rep from = Rep::quat;
  std::string to;            // a representation, angle or angular-velocity (default: the --from)
  std::string reference;     // empty: the previous record; "first"; or a rotation's values
  bool global = false;       // R_i+1 R_i^-1 (world frame) instead of R_i^-1 R_i+1 (body frame)
};

enum class Output { rotation, angle, velocity };

// What the options ask for: the output, the time's unit, the reference.
struct Plan {
  Output what = Output::rotation;
  Rep to;
  bool timed = false;  // (a time is read only where it is needed: angular velocity)
  std::optional<Pose> fixed;  // --reference VALUES
  bool first_reference = false;
};

Plan plan_of(const DeltaOptions& o, const Convention& conv, const Convention& out_conv) {
  Plan plan;
  Output& what = plan.what;
  Rep& to = plan.to;
  to = o.from;
  if (o.to == "angle") {
    what = Output::angle;
  } else if (o.to == "angular-velocity") {
    what = Output::velocity;
  } else if (!o.to.empty()) {
    const std::optional<Rep> r = parse_rep(o.to);
    if (!r) {
      throw UsageError("--to " + o.to + ": give a representation (" + rep_list(true) + "), angle or angular-velocity");
    }
    to = *r;
  }
  if (what != Output::rotation && out_conv.pose && !conv.pose) throw UsageError("--pose: give it for the input");
  if (!o.common.time_unit.empty() && time_unit_of(o.common, "") == TimeUnit::frames) {
    throw UsageError("--time-unit " + o.common.time_unit + ": delta takes s, ms, us or ns (frames need interp's --fps)");
  }
  plan.timed = what == Output::velocity;
  std::optional<Pose>& fixed = plan.fixed;
  const bool first_reference = plan.first_reference = o.reference == "first";
  if (!o.reference.empty() && !first_reference) {
    Notes notes;
    try {
      fixed = decode_pose(o.from, parse_values("--reference", o.reference), conv, notes);
    } catch (const InvalidValue& e) {
      throw UsageError(std::string("--reference: ") + e.what());
    }
  }
  if (plan.timed && (first_reference || fixed)) {
    throw UsageError("--to angular-velocity is the motion of each step over its time: it takes no --reference");
  }
  return plan;
}

// What the records before leave for the next: the record before (or the first), and
// the output's buffers.
struct State {
  std::optional<Pose> previous;
  std::optional<Rational> previous_time;
  std::string previous_text;
  io::Record shaped;  // the output record: the later record, its time a field of its own
  io::Layout layout;  // ... under its layout less the time
  const io::Layout* layout_of = nullptr;
  std::vector<double> values;
};

// Writes `values` for record `in` with its time as it was read, in its place (a field of
// its own before the output's values); the rest of the record as it is.
void emit_timed(State& st, const io::Record& in, Sink& out) {
  io::Record& shaped = st.shaped;
  shaped = in;
  const bool grouped = !shaped.groups.empty();
  const io::Layout* l = grouped ? shaped.groups.front().layout : shaped.layout;
  if (l != st.layout_of || l == nullptr) {
    st.layout_of = l;
    if (l != nullptr) st.layout = l->time_apart();
  }
  const std::size_t at = grouped ? shaped.groups.front().at : shaped.values_at;
  shaped.passthrough.insert(shaped.passthrough.begin() + static_cast<std::ptrdiff_t>(at),
                            io::Field{l != nullptr && !l->out.empty() ? l->out.front() : "", in.time, io::Field::Kind::text});
  if (grouped) {
    shaped.groups.front().at = at + 1;
    shaped.groups.front().layout = l != nullptr ? &st.layout : nullptr;
  } else {
    shaped.values_at = at + 1;
    shaped.layout = l != nullptr ? &st.layout : nullptr;
  }
  out.emit(shaped, st.values);
}

// The layouts of named records: a time (with --to angular-velocity) then the rotation's
// fields; the output in the rotation's place. Sets the flow's time position.
void add_layouts(Flow& flow, const DeltaOptions& o, const Plan& plan, const Convention& conv,
                 const Convention& out_conv) {
  io::Family time{{{"t"}, {"time"}, {"timestamp"}, {"%time"}, {"frame"}}, io::Family::Role::time, false};
  std::size_t time_position = 0;
  if (!o.common.time_column.empty()) {
    if (!plan.timed) throw UsageError("--time-column: the times are read for --to angular-velocity only");
    time_position = time_column_of(o.common.time_column).value_or(0);  // (checked when parsed)
    if (time_position == 0) {
      refuse_rotation_field("--time-column", o.common.time_column, o.from, conv);
      time = io::Family::named(o.common.time_column, io::Family::Role::time);
    }
    time.position = time_position;
  }
  // Quantities orient names itself carry their unit in the name, as EuRoC's do: degrees
  // are the default, and ROS and scipy users expect rad/s.
  const bool degrees = out_conv.unit == AngleUnit::degrees;
  const std::string per = degrees ? " [deg/s]" : " [rad/s]";
  const std::vector<std::string> velocity = {"wx" + per, "wy" + per, "wz" + per},
                                 angle = {degrees ? "angle [deg]" : "angle [rad]"};
  for (std::size_t count : value_counts(o.from, conv)) {
    std::vector<io::Family> in;
    if (plan.timed) in.push_back(time);
    for (io::Family& f : rotation_families(o.from, conv, count)) in.push_back(std::move(f));
    const int rotation = static_cast<int>(in.size()) - 1;
    std::vector<io::OutNames> outs;
    if (plan.timed) outs.push_back(io::OutNames{time.forms, 0});
    if (plan.what == Output::rotation) {
      outs = rotation_outs(plan.to, out_conv, conv.pose && !info(o.from).matrix ? rotation - 1 : -1, rotation);
    } else {
      outs.push_back(io::OutNames{{plan.what == Output::angle ? angle : velocity}, -1});
    }
    flow.layouts.push_back(io::Layout::flat(std::move(in), std::move(outs)));
  }
  flow.lead = time_position;
  flow.lead_flag = "--time-column " + o.common.time_column;
}

// How many of record `in`'s time units a second holds: --time-unit's, or its time field's.
Rational per_second(const CommonOptions& o, const io::Record& in, Notes& notes) {
  const io::Layout* l = in.layout != nullptr ? in.layout : in.groups.empty() ? nullptr : in.groups.front().layout;
  bool inferred = false;
  const TimeUnit unit = time_unit_of(o, l != nullptr ? l->time_unit : std::string(), in.time, &inferred);
  if (inferred) notes.caveat = kNanosecondsInferred;
  if (unit == TimeUnit::frames) {
    throw InvalidValue("the time field " + (l != nullptr && !l->out.empty() ? l->out.front() : std::string("")) +
                           " counts frames: delta needs times (--time-unit s reads the numbers as seconds)", 0);
  }
  return orient::per_second(unit, {});
}

// The relative motion from `a` to `b`: local a^-1 b, or global b a^-1.
Pose relative(bool global, const Pose& a, const Pose& b) {
  const Pose d = global ? compose(b, inverse(a)) : compose(inverse(a), b);
  return Pose{normalize(d.q), d.t};
}

// The output's values of motion `d`: its angle, its angular velocity over `seconds`, or
// the motion itself as plan.to.
void motion_values(const Plan& plan, const Convention& out_conv, const Pose& d, double seconds,
                   std::vector<double>& values, Notes& notes) {
  const double unit = out_conv.unit == AngleUnit::degrees ? 180 / kPi : 1;
  if (plan.what == Output::angle) {
    values.push_back(angle_between(UnitQuat(), d.q) * unit);
  } else if (plan.what == Output::velocity) {
    // An axial vector in the output's frame, as a rotation vector there is (P^T w).
    const Vec3 w = quat_to_rotvec(out_conv.frame ? from_reference(*out_conv.frame, d.q) : d.q) / seconds * unit;
    values.insert(values.end(), {w.x, w.y, w.z});
  } else {
    encode_pose(plan.to, d, out_conv, values, notes);
  }
}

int run_delta(const DeltaOptions& o, const std::vector<std::string>& args) {
  const Convention conv = o.common.convention();
  const Convention out_conv = o.common.output_convention();
  const Plan plan = plan_of(o, conv, out_conv);
  const Output what = plan.what;
  const Rep to = plan.to;
  const bool timed = plan.timed, first_reference = plan.first_reference;
  const std::optional<Pose>& fixed = plan.fixed;

  Flow flow;
  const std::size_t time_values = timed ? 1 : 0;
  const std::size_t per = value_counts(o.from, conv).front() + time_values;  // a record on the command line
  flow.accepts = [&](std::size_t n, bool command_line) {
    if (command_line) return n % per == 0 && n / per >= (first_reference || fixed ? 1 : 2);
    return n > time_values && takes_count(o.from, n - time_values, conv);
  };
  flow.expects = std::string(timed ? "a time, then " : "") + describe_values(o.from, conv);
  flow.keep_time = timed;
  std::function<void(State&, const io::Record&, Sink&, Notes&)> one;
  State state;
  flow.record = [&](const io::Record& in, Sink& out, Notes& notes) {
    if (in.line != 0) {
      one(state, in, out, notes);
      return;
    }
    // On the command line, the records one after another (each a time, then a rotation).
    io::Record r;
    for (std::size_t at = 0; at < in.values.size(); at += per) {
      r.clear();
      r.values.assign(in.values.begin() + static_cast<std::ptrdiff_t>(at), in.values.begin() + static_cast<std::ptrdiff_t>(at + per));
      if (timed) {
        io::append_number(r.time, r.values.front());
        r.line = 0;
      }
      try {
        one(state, r, out, notes);
      } catch (const InvalidValue& e) {
        rethrow_at(e, static_cast<int>(at));
      }
    }
  };
  // Against a fixed rotation, or the first once it is read, each record's output is its
  // own: under --threads each worker starts from the state the first records left.
  if (fixed || first_reference) {
    flow.per_thread = [&]() -> Flow::Record {
      return [&, s = state](const io::Record& in, Sink& out, Notes& notes) mutable { one(s, in, out, notes); };
    };
  }
  flow.one_thread = "each record's motion is from the record before it (--reference first or VALUES runs on --threads)";
  one = [&](State& st, const io::Record& in, Sink& out, Notes& notes) {
    auto& [previous, previous_time, previous_text, shaped, layout, layout_of, values] = st;
    (void)shaped, (void)layout, (void)layout_of;  // (emit_timed's)
    const std::span<const double> v = std::span<const double>(in.values).subspan(time_values);
    Pose p;
    try {
      p = decode_pose(o.from, v, conv, notes);
    } catch (const InvalidValue& e) {
      rethrow_at(e, static_cast<int>(time_values));
    }
    std::optional<Rational> t;
    Rational per_unit{1, 1};
    if (timed) {
      t = parse_time(in.time);
      if (!t) throw InvalidValue("not a time: " + io::shown(in.time) + " (a decimal or an integer)", 0);
      per_unit = per_second(o.common, in, notes);
    }
    const std::optional<Pose> base = fixed ? fixed : first_reference ? (previous ? previous : std::optional<Pose>(p)) : previous;
    if (!first_reference || !previous) previous = p;
    if (!base) {  // the first record of a stream of steps: nothing before it
      previous_time = t;
      previous_text = in.time;
      return;
    }
    double seconds = 0;
    if (timed) {
      const std::optional<Rational> dt = difference(*t, *previous_time);
      if (!dt || dt->num <= 0) {
        throw InvalidValue("times must strictly increase: " + in.time + " after " + previous_text, 0);
      }
      seconds = to_double(*quotient(*dt, per_unit));
    }
    values.clear();
    motion_values(plan, out_conv, relative(o.global, *base, p), seconds, values, notes);
    previous_time = t;
    previous_text = in.time;
    if (!timed) {
      out.emit(in, values);
      return;
    }
    emit_timed(st, in, out);
  };

  add_layouts(flow, o, plan, conv, out_conv);
  flow.hints = rotation_hints(o.from, conv);
  if (what == Output::rotation) {
    flow.scales = value_scales(to, out_conv);
  } else {
    flow.scales.assign(what == Output::angle ? 1 : 3, Scale{Scale::Kind::own, 0.0});
  }
  // (--columns with --time-column: the time first, as interp takes it)
  return run_flow(timed ? time_first_in_columns(o.common) : o.common, args, flow);
}

}  // namespace

void setup_delta(CLI::App& app, Context& ctx) {
  auto opts = std::make_shared<DeltaOptions>();
  CLI::App* cmd = app.add_subcommand("delta", "The motion between records: relative rotations, angles turned, angular velocity");
  cmd->allow_extras();
  add_rep_option(*cmd, "--from", opts->from, "Representation read (default quat)");
  cmd->add_option("--to", opts->to,
                  "Representation written (default: the --from), or angle (degrees turned), or "
                  "angular-velocity (each step's rotation vector over its time, per second)")
      ->type_name("REP");
  cmd->add_option("--reference", opts->reference,
                  "Against this instead of the previous record: first (the first record), or a rotation's values")
      ->type_name("first|VALUES");
  cmd->add_flag("--global", opts->global,
                "R_i+1 R_i^-1, in the world frame (default R_i^-1 R_i+1, in the body frame of record i)");
  add_options(*cmd, opts->common, kConventions | kOutputConventions | kOutputFrame | kPose | kRecordsIn | kRecordsOut | kErrors | kStrict | kTime);
  cmd->footer(
      "Values: a stream of rotations (or poses), one a record; each record after the first\n"
      "gets the motion from the one before it: R_i^-1 R_i+1 (T_i^-1 T_i+1 with --pose), as\n"
      "evo's relative pose error. --to angular-velocity reads a time first and writes\n"
      "wx wy wz, in degrees (or --radians) per second.\n\n"
      "Example (the turn from 30 to 90 degrees about z):\n"
      "  $ orient delta --from euler --to angle 0 0 30  0 0 90\n"
      "  60\n");
  cmd->callback([cmd, opts, &ctx] { ctx.status = run_delta(*opts, command_values(*cmd)); });
}

}  // namespace orient::cli
