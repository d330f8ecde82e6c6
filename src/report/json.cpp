#include "report/json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace nusselt::report {

Json& Json::push(Json v) {
  if (kind_ == Kind::null) kind_ = Kind::array;
  items_.push_back(std::move(v));
  return items_.back();
}

Json& Json::set(const std::string& key, Json v) {
  Json& slot = (*this)[key];
  slot = std::move(v);
  return slot;
}

Json& Json::operator[](const std::string& key) {
  if (kind_ == Kind::null) kind_ = Kind::object;
  for (auto& m : members_)
    if (m.first == key) return m.second;
  members_.emplace_back(key, Json());
  return members_.back().second;
}

const Json* Json::find(const std::string& key) const {
  for (const auto& m : members_)
    if (m.first == key) return &m.second;
  return nullptr;
}

std::string json_quote(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
    case '"':
      out += "\\\"";
      break;
    case '\\':
      out += "\\\\";
      break;
    case '\n':
      out += "\\n";
      break;
    case '\r':
      out += "\\r";
      break;
    case '\t':
      out += "\\t";
      break;
    case '<':
      out += "\\u003c";
      break; // safe inside an HTML <script> element
    case '>':
      out += "\\u003e";
      break;
    case '&':
      out += "\\u0026";
      break;
    default:
      if (c < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", c);
        out += buf;
      } else {
        out.push_back(char(c));
      }
    }
  }
  out.push_back('"');
  return out;
}

std::string json_number(double d) {
  if (!std::isfinite(d)) return "null";
  if (d == std::floor(d) && std::fabs(d) < 1e15) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", d);
    return buf;
  }
  char buf[40];
  for (int prec = 6; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, d);
    if (std::strtod(buf, nullptr) == d) break;
  }
  return buf;
}

void Json::dump_to(std::string& out, int indent, int depth) const {
  auto newline = [&](int d) {
    if (indent < 0) return;
    out.push_back('\n');
    out.append(size_t(indent * d), ' ');
  };
  switch (kind_) {
  case Kind::null:
    out += "null";
    break;
  case Kind::boolean:
    out += bool_ ? "true" : "false";
    break;
  case Kind::number:
    out += json_number(num_);
    break;
  case Kind::string:
    out += json_quote(str_);
    break;
  case Kind::array: {
    out.push_back('[');
    // Arrays of plain numbers stay on one line.
    bool flat = true;
    for (const Json& v : items_) flat = flat && v.kind_ != Kind::array && v.kind_ != Kind::object;
    for (size_t i = 0; i < items_.size(); ++i) {
      if (i) out += flat && indent >= 0 ? ", " : ",";
      if (!flat) newline(depth + 1);
      items_[i].dump_to(out, indent, depth + 1);
    }
    if (!flat && !items_.empty()) newline(depth);
    out.push_back(']');
    break;
  }
  case Kind::object: {
    out.push_back('{');
    for (size_t i = 0; i < members_.size(); ++i) {
      if (i) out.push_back(',');
      newline(depth + 1);
      out += json_quote(members_[i].first);
      out += indent >= 0 ? ": " : ":";
      members_[i].second.dump_to(out, indent, depth + 1);
    }
    if (!members_.empty()) newline(depth);
    out.push_back('}');
    break;
  }
  }
}

std::string Json::dump(int indent) const {
  std::string out;
  dump_to(out, indent, 0);
  return out;
}

} // namespace nusselt::report
