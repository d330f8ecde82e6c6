// The XML property layer of the scene parser: sources and lines, $name substitution, typed
// values, transforms, plugin properties, and the file resolver.
#include "parser_xml.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace nusselt::render::xml {
namespace {

bool exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

std::string join(const std::string& dir, const std::string& name) {
  if (name.empty() || name[0] == '/' || dir.empty()) return name;
  return dir.back() == '/' ? dir + name : dir + "/" + name;
}

} // namespace

Source& Ctx::add_source(const std::string& text, const std::string& file, const std::string& dir) {
  auto s = std::make_unique<Source>();
  s->file = file;
  s->dir = dir;
  s->line_starts.push_back(0);
  for (size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') s->line_starts.push_back(i + 1);
  const pugi::xml_parse_result r = s->doc.load_buffer(text.data(), text.size());
  if (!r) {
    const size_t off = size_t(std::max<ptrdiff_t>(0, r.offset));
    const size_t line = size_t(std::upper_bound(s->line_starts.begin(), s->line_starts.end(), off) -
                               s->line_starts.begin());
    throw SceneError(file + ":" + std::to_string(line) + ": malformed XML: " + r.description());
  }
  mark_used(s->doc);
  sources.push_back(std::move(s));
  return *sources.back();
}

// Every $name in the file counts as a use of -D name, read or not (Mitsuba substitutes all
// attributes up front; an ignored parameter's $name is no typo).
void Ctx::mark_used(pugi::xml_node n) const {
  for (pugi::xml_attribute a : n.attributes()) {
    const std::string v = a.value();
    for (size_t i = v.find('$'); i != std::string::npos; i = v.find('$', i + 1)) {
      size_t j = i + 1;
      while (j < v.size() && (std::isalnum((unsigned char)v[j]) || v[j] == '_')) ++j;
      const auto d = defines.find(v.substr(i + 1, j - i - 1));
      if (d != defines.end()) d->second = true;
    }
  }
  for (pugi::xml_node c : n.children()) mark_used(c);
}

const Source* Ctx::source_of(pugi::xml_node n) const {
  const pugi::xml_node root = n.root();
  for (const auto& s : sources)
    if (s->doc == root) return s.get();
  return nullptr;
}

std::string Ctx::where(pugi::xml_node n) const {
  const Source* s = source_of(n);
  if (!s) return sources.empty() ? "?" : sources.front()->file;
  const size_t off = size_t(std::max<ptrdiff_t>(0, n.offset_debug()));
  const size_t line = size_t(std::upper_bound(s->line_starts.begin(), s->line_starts.end(), off) -
                             s->line_starts.begin());
  return s->file + ":" + std::to_string(line);
}

void Ctx::fail(pugi::xml_node n, const std::string& msg) const {
  throw SceneError(where(n) + ": " + msg);
}

void Ctx::warn(pugi::xml_node n, const std::string& msg) const {
  scene->warnings.push_back(where(n) + ": warning: " + msg);
}

std::string Ctx::attr(pugi::xml_node n, const char* name) const {
  const pugi::xml_attribute a = n.attribute(name);
  return a ? subst(n, a.value()) : std::string();
}

std::string Ctx::subst(pugi::xml_node n, const std::string& s) const {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '$') {
      out += s[i];
      continue;
    }
    size_t j = i + 1;
    while (j < s.size() && (std::isalnum((unsigned char)s[j]) || s[j] == '_')) ++j;
    const std::string key = s.substr(i + 1, j - i - 1);
    if (key.empty()) fail(n, "a lone '$' in attribute value '" + s + "'");
    const auto it = vars.find(key);
    if (it == vars.end())
      fail(n, "undefined parameter '$" + key + "' (add <default name=\"" + key +
                  "\" value=\"...\"/> or -D " + key + "=...)");
    const auto d = defines.find(key);
    if (d != defines.end()) d->second = true;
    out += it->second;
    i = j - 1;
  }
  return out;
}

std::string Ctx::resolve(const std::string& name) const {
  if (!name.empty() && name[0] == '/') return exists(name) ? name : std::string();
  for (const std::string& p : paths)
    if (exists(join(p, name))) return join(p, name);
  if (exists(join(scene_dir, name))) return join(scene_dir, name);
  return exists(name) ? name : std::string();
}

std::string Ctx::searched(const std::string& name) const {
  if (!name.empty() && name[0] == '/') return "'" + name + "'";
  std::string s = "'" + join(scene_dir, name) + "'";
  for (const std::string& p : paths) s += ", '" + join(p, name) + "'";
  return s;
}

double Ctx::number(pugi::xml_node n, const std::string& s) const {
  const char* b = s.c_str();
  while (*b == ' ' || *b == '\t') ++b;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(b, &end);
  if (end == b) fail(n, "cannot parse '" + s + "' as a number");
  while (*end == ' ' || *end == '\t') ++end;
  if (*end) fail(n, "cannot parse '" + s + "' as a number");
  if (!std::isfinite(v)) fail(n, "value '" + s + "' is NaN or infinite");
  return v;
}
std::vector<double> Ctx::numbers(pugi::xml_node n, const std::string& s) const {
  std::vector<double> v;
  std::string cur;
  for (size_t i = 0; i <= s.size(); ++i) {
    const char c = i < s.size() ? s[i] : ' ';
    if (c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      if (!cur.empty()) v.push_back(number(n, cur)), cur.clear();
    } else {
      cur += c;
    }
  }
  return v;
}
V3 Ctx::xyz(pugi::xml_node n, double dflt) const {
  if (has(n, "value")) {
    const auto v = numbers(n, attr(n, "value"));
    if (v.size() == 1) return V3(v[0]);
    if (v.size() != 3) fail(n, "expected 1 or 3 numbers in value, got " + std::to_string(v.size()));
    return {v[0], v[1], v[2]};
  }
  V3 r(dflt);
  if (has(n, "x")) r.x = number(n, attr(n, "x"));
  if (has(n, "y")) r.y = number(n, attr(n, "y"));
  if (has(n, "z")) r.z = number(n, attr(n, "z"));
  return r;
}
V3 Ctx::triple(pugi::xml_node n, const char* name) const {
  if (!has(n, name)) fail(n, std::string("<") + n.name() + "> needs attribute '" + name + "'");
  const auto v = numbers(n, attr(n, name));
  if (v.size() != 3) fail(n, std::string("attribute '") + name + "' needs 3 numbers");
  return {v[0], v[1], v[2]};
}

Mat4 Ctx::transform(pugi::xml_node t) const {
  Mat4 m;
  for (pugi::xml_node c : t.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string op = c.name();
    Mat4 s;
    if (op == "translate") {
      s = Mat4::translate(xyz(c, 0));
    } else if (op == "scale") {
      s = Mat4::scale(xyz(c, 1));
    } else if (op == "rotate") {
      V3 axis = has(c, "value") ? triple(c, "value") : xyz(c, 0);
      if (has(c, "axis")) axis = triple(c, "axis");
      if (!(length(axis) > 0)) fail(c, "<rotate> needs a nonzero axis");
      if (!has(c, "angle")) fail(c, "<rotate> needs attribute 'angle' (degrees)");
      s = Mat4::rotate(axis, number(c, attr(c, "angle")));
    } else if (op == "matrix") {
      const auto v = numbers(c, attr(c, "value"));
      if (v.size() == 16) {
        for (int i = 0; i < 16; ++i) s.m[i / 4][i % 4] = v[i];
      } else if (v.size() == 9) {
        for (int i = 0; i < 9; ++i) s.m[i / 3][i % 3] = v[i];
      } else {
        fail(c, "<matrix> needs 16 (or 9) numbers, got " + std::to_string(v.size()));
      }
    } else if (op == "lookat") {
      const V3 o = triple(c, "origin"), tg = triple(c, "target");
      const V3 up = has(c, "up") ? triple(c, "up") : V3(0, 1, 0);
      if (!(length(tg - o) > 0)) fail(c, "<lookat> origin and target coincide");
      if (!(length(cross(up, tg - o)) > 0))
        fail(c, "<lookat> up is parallel to the view direction");
      s = Mat4::lookat(o, tg, up);
    } else {
      fail(c, "unknown transform operation <" + op + ">");
    }
    m = s * m;
  }
  return m;
}
Props::Props(const Ctx& ctx, pugi::xml_node plugin) : ctx_(ctx), plugin_(plugin) {
  for (pugi::xml_node c : plugin.children()) {
    if (c.type() != pugi::node_element || !is_value_tag(c.name())) continue;
    const std::string name = ctx.attr(c, "name");
    if (name.empty()) ctx.fail(c, "<" + std::string(c.name()) + "> needs a 'name' attribute");
    items_.push_back({name, c, false});
  }
}

pugi::xml_node Props::find(const std::string& name) {
  for (Item& i : items_)
    if (i.name == name) {
      i.used = true;
      return i.node;
    }
  return {};
}
bool Props::has(const std::string& name) const {
  for (const Item& i : items_)
    if (i.name == name) return true;
  return false;
}
double Props::get_float(const std::string& name, double dflt) {
  const pugi::xml_node n = find(name);
  if (!n) return dflt;
  expect(n, {"float", "integer"});
  return ctx_.number(n, value(n));
}
int Props::get_int(const std::string& name, int dflt) {
  const pugi::xml_node n = find(name);
  if (!n) return dflt;
  expect(n, {"integer"});
  const double v = ctx_.number(n, value(n));
  if (v != std::floor(v) || std::abs(v) > 1e9) ctx_.fail(n, "'" + name + "' must be an integer");
  return int(v);
}
bool Props::get_bool(const std::string& name, bool dflt) {
  const pugi::xml_node n = find(name);
  if (!n) return dflt;
  expect(n, {"boolean"});
  const std::string v = value(n);
  if (v == "true" || v == "1") return true;
  if (v == "false" || v == "0") return false;
  ctx_.fail(n, "'" + name + "' must be true or false, got '" + v + "'");
}
std::string Props::get_string(const std::string& name, const std::string& dflt) {
  const pugi::xml_node n = find(name);
  if (!n) return dflt;
  expect(n, {"string"});
  return value(n);
}
Rgb Props::get_rgb(const std::string& name, Rgb dflt) {
  const pugi::xml_node n = find(name);
  if (!n) return dflt;
  expect(n, {"rgb", "spectrum", "float"});
  if (std::string(n.name()) == "spectrum") return spectrum(n, name);
  const auto v = ctx_.numbers(n, value(n));
  if (v.size() == 1) return Rgb(v[0]);
  if (v.size() == 3) return {v[0], v[1], v[2]};
  ctx_.fail(n, "'" + name + "' needs 1 or 3 numbers");
}
// <spectrum>: a single value, wavelength:value pairs, an .spd file or a blackbody, converted
// as Mitsuba's RGB variants do: by the parameter's role (an emitter's, an unbounded one's
// like eta, or a reflectance).
Rgb Props::spectrum(pugi::xml_node n, const std::string& name) {
  namespace sp = spectra;
  const bool unbounded =
      name == "eta" || name == "k" || name == "int_ior" || name == "ext_ior" || name == "sigma_t";
  const sp::Role role = unbounded                                  ? sp::Role::unbounded
                        : std::string(plugin_.name()) == "emitter" ? sp::Role::emission
                                                                   : sp::Role::reflectance;
  if (ctx_.has(n, "type")) return blackbody(n, role);
  const bool has_value = ctx_.has(n, "value"), has_file = ctx_.has(n, "filename");
  if (has_value == has_file) ctx_.fail(n, "<spectrum> needs exactly one of 'value' and 'filename'");
  sp::Tabulated tab;
  std::string err;
  if (has_value) {
    const std::string text = ctx_.attr(n, "value");
    if (text.find(':') == std::string::npos) {
      const auto v = ctx_.numbers(n, text);
      if (v.size() != 1)
        ctx_.fail(n, "<spectrum> value needs one number or wavelength:value pairs (use <rgb> "
                     "for three numbers)");
      return sp::uniform_to_srgb(v[0], role);
    }
    if (!sp::parse_pairs(text, &tab, &err))
      ctx_.fail(n, "<spectrum name=\"" + name + "\">: " + err);
  } else {
    const std::string file = ctx_.attr(n, "filename"), path = ctx_.resolve(file);
    if (path.empty())
      ctx_.fail(n, "cannot open spectrum file '" + file + "' (looked for " + ctx_.searched(file) +
                       ")");
    std::ifstream f(path, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    if (!f || !sp::parse_spd(ss.str(), &tab, &err))
      ctx_.fail(n, "spectrum file '" + path + "': " + (err.empty() ? "cannot read" : err));
  }
  bool clamped = false;
  const Rgb c = sp::tabulated_to_srgb(tab, role, &clamped);
  if (!finite(c)) ctx_.fail(n, "spectrum '" + name + "' overflows (values too large)");
  if (clamped) ctx_.warn(n, "spectrum '" + name + "' is out of the sRGB gamut; clamped");
  return c;
}
Rgb Props::blackbody(pugi::xml_node n, spectra::Role role) {
  if (ctx_.attr(n, "type") != "blackbody")
    ctx_.fail(n, "unknown spectrum plugin \"" + ctx_.attr(n, "type") + "\" (supported: blackbody)");
  if (role != spectra::Role::emission)
    ctx_.fail(n, "a blackbody spectrum is an emission spectrum: use it inside an <emitter>");
  check_children(ctx_, n, {});
  Props bp(ctx_, n);
  const pugi::xml_node tn = bp.find("temperature");
  if (!tn) ctx_.fail(n, "<spectrum type=\"blackbody\"> needs a 'temperature' (kelvin)");
  const double kelvin = bp.get_float("temperature", 0);
  if (!(kelvin > 0 && kelvin < 1e6)) ctx_.fail(tn, "'temperature' must be in (0, 1e6) kelvin");
  bp.finish();
  return spectra::blackbody_srgb(kelvin);
}
std::optional<V3> Props::get_point(const std::string& name) {
  const pugi::xml_node n = find(name);
  if (!n) return std::nullopt;
  expect(n, {"point", "vector"});
  return ctx_.xyz(n, 0);
}
std::optional<Mat4> Props::get_transform(const std::string& name) {
  const pugi::xml_node n = find(name);
  if (!n) return std::nullopt;
  expect(n, {"transform"});
  return ctx_.transform(n);
}
// Unused parameters: warnings for the ones that only affect things we do not model.
void Props::finish(std::initializer_list<const char*> harmless) {
  static const char* kHarmless[] = {"pixel_format",
                                    "component_format",
                                    "file_format",
                                    "banner",
                                    "near_clip",
                                    "far_clip",
                                    "sample_border",
                                    "face_normals",
                                    "sample_visible",
                                    "jitter",
                                    "shutter_open",
                                    "shutter_close",
                                    "srgb",
                                    "compensate",
                                    "stddev",
                                    "crop_width",
                                    "crop_height",
                                    "crop_offset_x",
                                    "crop_offset_y",
                                    "focus_distance",
                                    "principal_point_offset_x",
                                    "principal_point_offset_y"};
  for (const Item& i : items_) {
    if (i.used) continue;
    bool ok = false;
    for (const char* h : kHarmless) ok |= i.name == h;
    for (const char* h : harmless) ok |= i.name == h;
    const std::string msg = "parameter '" + i.name + "' of <" + plugin_.name() + " type=\"" +
                            ctx_.attr(plugin_, "type") + "\">";
    if (ok)
      ctx_.warn(i.node, "ignoring " + msg);
    else
      ctx_.fail(i.node, "unknown " + msg);
  }
}

std::string Props::value(pugi::xml_node n) {
  if (!ctx_.has(n, "value") && std::string(n.name()) != "point" &&
      std::string(n.name()) != "vector")
    ctx_.fail(n, "<" + std::string(n.name()) + "> needs a 'value' attribute");
  return ctx_.attr(n, "value");
}
void Props::expect(pugi::xml_node n, std::initializer_list<const char*> tags) {
  for (const char* t : tags)
    if (std::string(n.name()) == t) return;
  ctx_.fail(n, "parameter '" + ctx_.attr(n, "name") + "' has the wrong type <" + n.name() + ">");
}
bool is_value_tag(const std::string& t) {
  return t == "float" || t == "integer" || t == "boolean" || t == "string" || t == "rgb" ||
         t == "spectrum" || t == "point" || t == "vector" || t == "transform";
}

// Child plugin elements other than the listed tags are errors.
void check_children(const Ctx& ctx, pugi::xml_node n, std::initializer_list<const char*> allowed) {
  for (pugi::xml_node c : n.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string t = c.name();
    if (is_value_tag(t)) continue;
    bool ok = false;
    for (const char* a : allowed) ok |= t == a;
    if (!ok)
      ctx.fail(c, "unexpected element <" + t + "> inside <" + n.name() + " type=\"" +
                      ctx.attr(n, "type") + "\">");
  }
}

} // namespace nusselt::render::xml
