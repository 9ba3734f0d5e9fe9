// JSON Lines and JSON documents written: a record as an array of numbers, an object with
// the input's members in place, or a document of them.
#include <algorithm>
#include <cmath>

#include "io/fields.hpp"
#include "io/format.hpp"
#include "io/number.hpp"
#include "io/text.hpp"

namespace orient::io {

namespace {

class JsonWriter : public Writer {
 public:
  JsonWriter(Output& out, int precision, bool document)
      : out_(&out), precision_(precision), document_(document) {}
  std::unique_ptr<Writer> fork(Output& out) const override {
    auto w = std::make_unique<JsonWriter>(*this);
    w->out_ = &out;
    return w;
  }

  void write(const Record& in, std::span<const double> values) override {
    if (!document_ && in.layout == nullptr && in.groups.empty() && in.passthrough.empty() && values.size() <= 16) {
      char* p = out_->room(16 * (kMaxNumber + 1) + 2);  // the common line, [numbers], formatted in place
      *p++ = '[';
      p = write_numbers(p, values, ',', precision_);
      *p++ = ']';
      *p++ = '\n';
      out_->commit(p);
      out_->end_record();
      return;
    }
    check_text(in);
    if (!document_ && in.layout != nullptr && in.groups.empty() && in.passthrough.empty() && in.values_at == 0 &&
        flat_object(*in.layout, values)) {
      return;
    }
    std::string& b = out_->buffer();
    if (document_) b += count_++ == 0 ? "[\n" : ",\n";
    const bool named = in.layout != nullptr || (!in.groups.empty() && in.groups.front().layout != nullptr);
    if (!named && in.passthrough.empty()) {
      array(values, 0);
    } else if (!named) {
      positional(in, values);
    } else {
      object(in, values);
    }
    if (!document_) b += '\n';
    out_->end_record();
  }

  void finish() override {
    if (!document_) return;
    out_->buffer() += count_ == 0 ? "[]\n" : "\n]\n";
  }

 private:
  // JSON text is UTF-8 (RFC 8259): a CSV field or header name that is not (Latin-1 from an
  // old spreadsheet) is refused before anything of the record is written. Names and values
  // from JSON input were checked by its reader.
  void check_text(const Record& in) {
    // The output names of a layout: read from a CSV header, they keep its prefixes and
    // units (checked once a layout).
    auto check_names = [&](const Layout* l) {
      if (l == nullptr || l == checked_) return;
      for (const std::string& n : l->out) {
        if (!detail::is_valid_utf8(n)) {
          throw RecordRejected("the field name " + shown(n) + " is not valid UTF-8, as JSON requires");
        }
      }
      checked_ = l;
    };
    check_names(in.layout);
    for (const Group& g : in.groups) check_names(g.layout);
    for (const Field& f : in.passthrough) {
      if (f.kind == Field::Kind::json) continue;
      if (!detail::is_valid_utf8(f.name)) {
        throw RecordRejected("the field name " + shown(f.name) + " is not valid UTF-8, as JSON requires");
      }
      if (!detail::is_valid_utf8(f.text)) {
        throw RecordRejected("field " + shown(f.name) + " is not valid UTF-8, as JSON requires: " +
                             shown(f.text));
      }
    }
  }

  // object() of a record named by a flat layout alone, {"w":..,"x":..}, formatted in
  // place when its names need no escapes (the field names of every tool); false, with
  // nothing written, for any other record.
  bool flat_object(const Layout& l, std::span<const double> values) {
    if ((!l.parts.empty() && !l.flat_out) || (l.nested && !l.flat_out)) return false;
    const std::size_t keys = std::min(values.size(), l.out.size());
    std::size_t bytes = 3;  // {}\n
    for (std::size_t n = 0; n < keys; ++n) {
      if (!detail::is_plain_json_string(l.out[n])) return false;
      bytes += l.out[n].size() + 4 + kMaxNumber;  // ,"name":number
    }
    char* p = out_->room(bytes);
    *p++ = '{';
    for (std::size_t n = 0; n < keys; ++n) {
      if (n != 0) *p++ = ',';
      *p++ = '"';
      p = std::copy(l.out[n].begin(), l.out[n].end(), p);
      *p++ = '"';
      *p++ = ':';
      p = write_number(p, values[n], precision_);
    }
    *p++ = '}';
    *p++ = '\n';
    out_->commit(p);
    out_->end_record();
    return true;
  }

  // A number JSON readers read as the number it says: 1e400 is JSON's grammar but no
  // reader's double, so it is written as a string.
  static bool is_finite_json_number(const std::string& text) {
    if (!detail::is_json_number(text)) return false;
    const std::optional<double> v = parse_number(text);
    return v && std::isfinite(*v);
  }

  void array(std::span<const double> values, std::size_t group) {
    std::string& b = out_->buffer();
    b += '[';
    for (std::size_t n = 0; n < values.size(); ++n) {
      if (n != 0) b += ',';
      if (group != 0 && n % group == 0) b += '[';
      append_number(b, values[n], precision_);
      if (group != 0 && n % group == group - 1) b += ']';
    }
    b += ']';
  }

  // A pass-through field's value: JSON as it came, or a CSV field as a number when it is
  // one JSON can read, else as a string.
  void field_value(const Field& f) {
    std::string& b = out_->buffer();
    if (f.kind == Field::Kind::json) {
      b.append(f.text);  // checked by the JSON reader
      return;
    }
    const std::string text = detail::field_text(f);
    if (is_finite_json_number(text)) {
      b.append(text);
    } else {
      detail::append_json_string(b, text);
    }
  }

  // An array whose other elements (--columns by position) stay in place.
  void positional(const Record& in, std::span<const double> values) {
    std::string& b = out_->buffer();
    b += '[';
    bool first = true;
    for_each_part(
        in, values.size(),
        [&](const Field& f) {
          if (!first) b += ',';
          first = false;
          field_value(f);
        },
        [&](const Layout*, std::size_t from, std::size_t count, const Group*) {
          for (std::size_t n = from; n < from + count; ++n) {
            if (!first) b += ',';
            first = false;
            append_number(b, values[n], precision_);
          }
        });
    b += ']';
  }

  void object(const Record& in, std::span<const double> values) {
    std::string& b = out_->buffer();
    b += '{';
    bool first = true;
    auto key = [&](std::string_view k) {
      if (!first) b += ',';
      first = false;
      detail::append_json_string(b, k);
      b += ':';
    };
    for_each_part(
        in, values.size(),
        [&](const Field& f) {
          key(f.name);
          field_value(f);
        },
        [&](const Layout* l, std::size_t from, std::size_t count, const Group* g) {
          if (l == nullptr) return;
          const bool inside = g != nullptr && !g->object_key.empty();
          if (inside) {  // the object that held the values, with the output in its holes
            key(g->object_key);
            std::size_t text = 0;
            for (const Hole& h : g->holes) {
              b.append(g->object_text, text, h.at - text);
              text = h.at;
              first = true;
              const std::size_t at = from + std::min(h.first, count);
              const std::size_t n = std::min(h.count, from + count - at);
              if (l->nested && !l->flat_out) {  // an array member inside the object
                key(l->nested_out);
                array(values.subspan(at, n), l->group);
              } else {
                for (std::size_t k = at; k < at + n; ++k) {
                  const std::string_view name = l->out[k - from];  // (its path is the object's)
                  key(name.starts_with(h.path) ? name.substr(h.path.size()) : name);
                  append_number(b, values[k], precision_);
                }
              }
            }
            b.append(g->object_text, text);
            first = false;
            return;
          }
          if (!l->parts.empty() && !l->flat_out) {  // --to all: a member a representation
            std::size_t at = from;
            for (const Part& p : l->parts) {
              key(p.name);
              array(values.subspan(at, p.count), p.rows);
              at += p.count;
            }
          } else if (l->nested && !l->flat_out) {
            const std::size_t lead = std::min(l->leading, count);
            const std::size_t trail = std::min(l->trailing, count - lead);
            for (std::size_t n = 0; n < lead; ++n) {
              key(l->out[n]);
              append_number(b, values[from + n], precision_);
            }
            key(l->nested_out);
            array(values.subspan(from + lead, count - lead - trail), l->group);
            for (std::size_t n = count - trail; n < count; ++n) {
              key(l->out[l->out.size() - (count - n)]);
              append_number(b, values[from + n], precision_);
            }
          } else {
            for (std::size_t n = 0; n < count && n < l->out.size(); ++n) {
              key(l->out[n]);
              append_number(b, values[from + n], precision_);
            }
          }
        });
    b += '}';
  }

  Output* out_;
  int precision_;
  bool document_;
  std::size_t count_ = 0;
  const Layout* checked_ = nullptr;  // the layout whose output names were last checked
};

}  // namespace

std::unique_ptr<Writer> make_json_writer(Output& out, int precision, bool document) {
  return std::make_unique<JsonWriter>(out, precision, document);
}

}  // namespace orient::io
