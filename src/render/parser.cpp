// Mitsuba 3 XML subset -> Scene: the scene level (shapes, BSDFs, emitters, <default>,
// <path>, <include>). The property layer is parser_xml.*, the meshes parser_mesh.* and
// shapes/, the sensor and the integrator parser_sensor.*.
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "parser_bsdf.h"
#include "parser_emitter.h"
#include "parser_info.h"
#include "parser_mesh.h"
#include "parser_sensor.h"
#include "parser_texture.h"
#include "parser_xml.h"
#include "scene.h"

namespace nusselt::render {
namespace {

constexpr int kMaxIncludeDepth = 15; // as Mitsuba's

Emitter parse_emitter(xml::Ctx& ctx, pugi::xml_node n, int shape) {
  const std::string type = ctx.attr(n, "type");
  xml::check_children(ctx, n, {"texture", "ref"});
  xml::Props p(ctx, n);
  Emitter e;
  if (type == "area") {
    if (shape < 0) ctx.fail(n, "an <emitter type=\"area\"> must be nested in a <shape>");
    const Shape& s = ctx.scene->shapes[size_t(shape)];
    e.kind = s.kind == Shape::Kind::sphere ? Emitter::Kind::sphere_area : Emitter::Kind::mesh_area;
    parse_area_radiance(ctx, p, n, s, &e);
    e.shape = shape;
  } else if (shape >= 0) {
    ctx.fail(n, "only <emitter type=\"area\"> can be nested in a <shape>");
  } else if (type == "point") {
    e.kind = Emitter::Kind::point;
    e.intensity = p.get_rgb("intensity", Rgb(1));
    const auto tw = p.get_transform("to_world");
    const auto pos = p.get_point("position");
    e.position = pos ? *pos : tw ? tw->point(V3(0)) : V3(0);
  } else if (type == "directional") {
    e.kind = Emitter::Kind::directional;
    e.irradiance = p.get_rgb("irradiance", Rgb(1));
    const auto tw = p.get_transform("to_world");
    const auto dir = p.get_point("direction");
    const V3 d = dir ? *dir : tw ? tw->vector(V3(0, 0, 1)) : V3(0, 0, 1);
    if (!(length(d) > 0)) ctx.fail(n, "directional emitter with a zero direction");
    e.to_light = -normalize(d);
    const pugi::xml_node an = p.find("angle");
    const double angle = an ? ctx.number(an, ctx.attr(an, "value")) : 0;
    if (!(angle >= 0 && angle <= 180)) ctx.fail(an, "'angle' must be in [0, 180] degrees");
    e.half_angle = angle * kPi / 360;
    if (e.half_angle > 0) {
      // Irradiance at normal incidence = L * pi * sin^2(half angle).
      const double s = std::sin(e.half_angle);
      e.radiance = e.irradiance / (kPi * s * s);
    }
  } else if (type == "constant") {
    e.kind = Emitter::Kind::constant;
    e.radiance = p.get_rgb("radiance", Rgb(1));
  } else if (!parse_emitter_plugin(ctx, p, n, type, &e)) {
    ctx.fail(n, "unknown emitter plugin \"" + type +
                    "\" (supported: area, point, directional, constant, spot, envmap)");
  }
  check_texture_params(ctx, n, emitter_texture_params(type));
  p.finish();
  if (!finite(e.radiance)) ctx.fail(n, "emitter radiance is not finite");
  if (std::min({e.radiance.x, e.radiance.y, e.radiance.z, e.intensity.x, e.intensity.y,
                e.intensity.z, e.irradiance.x, e.irradiance.y, e.irradiance.z}) < 0)
    ctx.fail(n, "emitter radiance, intensity or irradiance is negative");
  return e;
}

void add_emitter(xml::Ctx& ctx, pugi::xml_node n, const Emitter& e) {
  Scene& sc = *ctx.scene;
  const int idx = int(sc.emitters.size());
  if (e.kind == Emitter::Kind::constant) {
    if (sc.environment >= 0) ctx.fail(n, "more than one constant emitter");
    sc.environment = idx;
  }
  if (e.kind == Emitter::Kind::directional && e.half_angle > 0) sc.suns.push_back(idx);
  if (e.shape >= 0) sc.shapes[size_t(e.shape)].emitter = idx;
  sc.emitters.push_back(e);
}

std::string read_file(const std::string& path, bool* ok);

// A mesh file named by the shape's `filename`, read by its format's reader.
void add_mesh_file(xml::Ctx& ctx, pugi::xml_node n, xml::Props& p, const std::string& type,
                   const Mat4& m, Shape* s) {
  const pugi::xml_node fn = p.find("filename");
  if (!fn) ctx.fail(n, "<shape type=\"" + type + "\"> needs a 'filename' string");
  const std::string name = ctx.attr(fn, "value"), path = ctx.resolve(name);
  const std::string what = type == "obj" ? "OBJ" : type == "ply" ? "PLY" : "serialized";
  if (path.empty())
    ctx.fail(fn, "cannot open " + what + " file '" + name + "' (looked for " + ctx.searched(name) +
                     ")");
  const bool face_normals = p.get_bool("face_normals", false);
  MeshData d;
  if (type == "obj") {
    d = read_obj(path, ctx.where(fn));
  } else {
    bool ok = false;
    const std::string bytes = read_file(path, &ok);
    if (!ok) ctx.fail(fn, "cannot read " + what + " file '" + path + "'");
    std::string err;
    const int index = type == "serialized" ? p.get_int("shape_index", 0) : 0;
    if (!(type == "ply" ? read_ply(bytes, &d, &err) : read_serialized(bytes, index, &d, &err)))
      ctx.fail(fn, what + " file '" + path + "': " + err);
  }
  const size_t before = s->indices.size();
  add_mesh(*s, m, d, face_normals);
  if (s->indices.size() == before) ctx.fail(fn, what + " file '" + path + "' has no triangles");
}

void parse_shape(xml::Ctx& ctx, pugi::xml_node n, const Mat4& outer);

// <shape type="shapegroup" id>: its shapes are kept until an <shape type="instance"> with
// <ref id> places them (flattened: each instance adds transformed copies).
void parse_shapegroup(xml::Ctx& ctx, pugi::xml_node n) {
  const std::string id = ctx.attr(n, "id");
  if (id.empty()) ctx.fail(n, "a shapegroup needs an 'id'");
  xml::check_children(ctx, n, {"shape"});
  xml::Props p(ctx, n);
  p.finish();
  for (pugi::xml_node c : n.children("shape"))
    if (ctx.attr(c, "type") == "shapegroup" || ctx.attr(c, "type") == "instance")
      ctx.fail(c, "a shapegroup cannot hold shapegroups or instances");
  ctx.shapegroups[id] = n;
}

void parse_instance(xml::Ctx& ctx, pugi::xml_node n, const Mat4& outer) {
  xml::check_children(ctx, n, {"ref"});
  xml::Props p(ctx, n);
  const Mat4 m = outer * p.get_transform("to_world").value_or(Mat4());
  p.finish();
  int refs = 0;
  for (pugi::xml_node r : n.children("ref")) {
    ++refs;
    const auto g = ctx.shapegroups.find(ctx.attr(r, "id"));
    if (g == ctx.shapegroups.end())
      ctx.fail(r, "no shapegroup with id '" + ctx.attr(r, "id") + "' (declare it first)");
    for (pugi::xml_node c : g->second.children("shape")) parse_shape(ctx, c, m);
  }
  if (refs != 1) ctx.fail(n, "an instance needs exactly one <ref id=\"...\"/> to a shapegroup");
}

void parse_shape(xml::Ctx& ctx, pugi::xml_node n, const Mat4& outer) {
  const std::string type = ctx.attr(n, "type");
  if (type == "shapegroup") return parse_shapegroup(ctx, n);
  if (type == "instance") return parse_instance(ctx, n, outer);
  xml::check_children(ctx, n, {"bsdf", "ref", "emitter"});
  xml::Props p(ctx, n);
  Shape s;
  s.where = ctx.where(n);
  const Mat4 m = outer * p.get_transform("to_world").value_or(Mat4());
  if (type == "sphere") {
    s.kind = Shape::Kind::sphere;
    const V3 c = p.get_point("center").value_or(V3(0));
    const double r = p.get_float("radius", 1);
    if (!(r > 0)) ctx.fail(n, "sphere radius must be positive");
    s.center = m.point(c);
    const double det = m.det3();
    if (!(std::abs(det) > 0)) ctx.fail(n, "degenerate to_world transform");
    const double sx = length(m.vector({1, 0, 0})), sy = length(m.vector({0, 1, 0})),
                 sz = length(m.vector({0, 0, 1}));
    if (std::abs(sx - sy) > 1e-6 * sx || std::abs(sx - sz) > 1e-6 * sx)
      ctx.warn(n, "non-uniform scale on a sphere; using the mean scale");
    s.radius = r * std::cbrt(std::abs(det));
  } else if (type == "rectangle") {
    add_rectangle(s, m);
  } else if (type == "disk") {
    add_disk(s, m);
  } else if (type == "cube") {
    add_cube(s, m);
  } else if (type == "obj" || type == "ply" || type == "serialized") {
    if (!(std::abs(m.det3()) > 0)) ctx.fail(n, "degenerate to_world transform");
    add_mesh_file(ctx, n, p, type, m, &s);
  } else {
    ctx.fail(n, "unknown shape plugin \"" + type +
                    "\" (supported: sphere, obj, ply, serialized, rectangle, cube, disk, "
                    "shapegroup, instance)");
  }
  s.flip_normals = p.get_bool("flip_normals", false);
  if (s.flip_normals) {
    for (V3& fnrm : s.face_normals) fnrm = -fnrm;
    for (V3& vn : s.normals) vn = -vn;
  }
  for (const V3& q : s.positions)
    if (!finite(q)) ctx.fail(n, "shape has non-finite coordinates (check to_world)");

  // BSDF: nested, referenced, or the default diffuse.
  int bsdf = -1, count = 0;
  for (pugi::xml_node c : n.children()) {
    const std::string t = c.name();
    if (t == "bsdf") bsdf = parse_bsdf(ctx, c), ++count;
    if (t == "ref") bsdf = ref_bsdf(ctx, c), ++count;
  }
  if (count > 1) ctx.fail(n, "a shape can have only one BSDF");
  if (count == 0) {
    Bsdf d;
    d.finalize();
    ctx.scene->bsdfs.push_back(d);
    bsdf = int(ctx.scene->bsdfs.size()) - 1;
  }
  s.bsdf = ctx.scene->bsdfs[size_t(bsdf)].kind == Bsdf::Kind::null ? -1 : bsdf;
  p.finish();

  ctx.scene->shapes.push_back(std::move(s));
  const int si = int(ctx.scene->shapes.size()) - 1;
  int emitters = 0;
  for (pugi::xml_node c : n.children("emitter")) {
    if (++emitters > 1) ctx.fail(c, "a shape can carry only one emitter");
    add_emitter(ctx, c, parse_emitter(ctx, c, si));
  }
  Shape& sh = ctx.scene->shapes.back();
  if (sh.emitter >= 0 && sh.kind == Shape::Kind::mesh) compute_area_cdf(sh);
}

bool is_dir(const std::string& p) {
  struct stat st;
  return ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string dirname_of(const std::string& path) {
  const size_t s = path.find_last_of('/');
  if (s == std::string::npos) return ".";
  if (s == 0) return "/";
  return path.substr(0, s);
}

std::string read_file(const std::string& path, bool* ok) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  if (f) ss << f.rdbuf();
  *ok = f && !f.bad();
  return ss.str();
}

void parse_children(xml::Ctx& ctx, pugi::xml_node root, int depth);

// <include filename="..."/>: resolved like any file of the scene (the <path> folders, then
// the top-level scene's folder, never the including file's); a <scene> root is spliced in
// place, any other root element is parsed as one element of the scene.
void parse_include(xml::Ctx& ctx, pugi::xml_node c, int depth) {
  for (pugi::xml_attribute a : c.attributes())
    if (std::string(a.name()) != "filename")
      ctx.fail(c, "<include> has an unknown attribute '" + std::string(a.name()) + "'");
  const std::string name = ctx.attr(c, "filename");
  if (name.empty()) ctx.fail(c, "<include> needs a 'filename' attribute");
  if (depth >= kMaxIncludeDepth)
    ctx.fail(c, "<include> nested more than " + std::to_string(kMaxIncludeDepth) + " deep");
  const std::string path = ctx.resolve(name);
  if (path.empty() || is_dir(path))
    ctx.fail(c, "included file '" + name + "' not found (looked for " + ctx.searched(name) + ")");
  bool ok = false;
  const std::string text = read_file(path, &ok);
  if (!ok) ctx.fail(c, "cannot read included file '" + path + "'");
  const xml::Source& src = ctx.add_source(text, path, dirname_of(path));
  const pugi::xml_node r = src.doc.document_element();
  if (!r) throw SceneError(path + ":1: no root element");
  if (std::string(r.name()) == "scene")
    parse_children(ctx, r, depth + 1);
  else
    parse_children(ctx, src.doc, depth + 1); // the root element itself
}

// <path value="..."/>: a folder searched first for files named later; relative to the
// current file's folder, else found through the folders already known.
void parse_path(xml::Ctx& ctx, pugi::xml_node c) {
  const std::string v = ctx.attr(c, "value");
  if (v.empty()) ctx.fail(c, "<path> needs a 'value' attribute");
  const xml::Source* src = ctx.source_of(c);
  std::string dir = v;
  if (v[0] != '/') {
    dir = (src ? src->dir : ctx.scene_dir) + "/" + v;
    if (!is_dir(dir)) dir = ctx.resolve(v);
  }
  if (dir.empty() || !is_dir(dir)) ctx.fail(c, "<path>: folder '" + v + "' not found");
  ctx.paths.insert(ctx.paths.begin(), dir);
}

void parse_children(xml::Ctx& ctx, pugi::xml_node root, int depth) {
  for (pugi::xml_node c : root.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string tag = c.name();
    if (tag == "default") {
      const std::string k = c.attribute("name").value();
      if (k.empty() || !c.attribute("value")) ctx.fail(c, "<default> needs 'name' and 'value'");
      const auto d = ctx.defines.find(k);
      if (d != ctx.defines.end())
        d->second = true; // -D wins
      else
        ctx.vars[k] = ctx.subst(c, c.attribute("value").value());
    } else if (tag == "path") {
      parse_path(ctx, c);
    } else if (tag == "include") {
      parse_include(ctx, c, depth);
    } else if (tag == "bsdf") {
      parse_bsdf(ctx, c);
    } else if (tag == "texture") {
      parse_texture(ctx, c);
    } else if (tag == "shape") {
      parse_shape(ctx, c, Mat4());
    } else if (tag == "emitter") {
      add_emitter(ctx, c, parse_emitter(ctx, c, -1));
    } else if (tag == "sensor") {
      parse_sensor(ctx, c);
    } else if (tag == "integrator") {
      parse_integrator(ctx, c);
    } else {
      ctx.fail(c, "unknown element <" + tag + "> in <scene>");
    }
  }
}

std::shared_ptr<const Scene> parse(const std::string& text, const std::string& name,
                                   const std::map<std::string, std::string>& defines,
                                   const std::string& base_dir) {
  auto scene = std::make_shared<Scene>();
  xml::Ctx ctx;
  ctx.scene = scene.get();
  ctx.scene_dir = base_dir;
  ctx.vars = defines;
  for (const auto& d : defines) ctx.defines[d.first] = false;
  const xml::Source& src = ctx.add_source(text, name, base_dir);
  const pugi::xml_node root = src.doc.child("scene");
  if (!root) throw SceneError(name + ":1: no <scene> root element");
  if (!root.attribute("version")) ctx.warn(root, "<scene> has no version attribute");
  parse_children(ctx, root, 0);
  double sc = 1;
  for (const Shape& s : scene->shapes) {
    if (s.kind == Shape::Kind::sphere)
      sc = std::max(sc, max_comp(vmax(s.center, -s.center)) + s.radius);
    for (const V3& q : s.positions) sc = std::max(sc, max_comp(vmax(q, -q)));
  }
  scene->scene_scale = sc;
  if (ctx.sensors == 0) default_sensor(ctx, root);
  scene->camera_origin = scene->camera_to_world.point(V3(0));
  scene->camera_forward = normalize(scene->camera_to_world.vector(V3(0, 0, 1)));
  scene->build_accel();
  // A -D the scene never declares nor uses is a typo, not a no-op. (Checked last, so that
  // errors in the scene itself come first and fuzzing still reaches build_accel.)
  for (const auto& d : ctx.defines)
    if (!d.second)
      throw SceneError(name + ": -D " + d.first + "=" + defines.at(d.first) +
                       ": the scene has no parameter '" + d.first + "' (no <default name=\"" +
                       d.first + "\"> and no $" + d.first + ")");
  return scene;
}

} // namespace

std::shared_ptr<const Scene> load_scene_file(const std::string& path,
                                             const std::map<std::string, std::string>& defines) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw SceneError(path + ": cannot open scene file");
  std::stringstream ss;
  ss << f.rdbuf();
  if (f.bad()) throw SceneError(path + ": cannot read scene file");
  return parse(ss.str(), path, defines, dirname_of(path));
}

std::shared_ptr<const Scene> load_scene_string(const std::string& xml, const std::string& name,
                                               const std::map<std::string, std::string>& defines,
                                               const std::string& base_dir) {
  return parse(xml, name, defines, base_dir);
}

const char* filter_name(const Scene& s) {
  switch (s.filter) {
  case FilterKind::box:
    return "box";
  case FilterKind::tent:
    return "tent";
  default:
    return "gaussian";
  }
}

SceneInfo scene_info(const Scene& s) {
  SceneInfo i;
  i.width = s.crop_width, i.height = s.crop_height, i.spp = s.spp, i.sampler = s.sampler;
  i.light_sampling = s.light_sampling;
  i.light_selection = s.light_selection;
  i.integrator = s.integrator;
  i.shapes = s.shapes.size(), i.emitters = s.emitters.size();
  i.warnings = s.warnings;
  return i;
}

} // namespace nusselt::render
