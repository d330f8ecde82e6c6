// <sensor> (perspective, orthographic) with <film> and <sampler>, Mitsuba's default camera,
// and <integrator> (direct, path, moment): Mitsuba 3's parameters and defaults.
#include "parser_sensor.h"

#include <cmath>
#include <limits>

#include "camera.h"
#include "scene.h"

namespace nusselt::render {
namespace {

// Mitsuba's field of view: `fov` along `fov_axis` (default x), or `focal_length` (default
// "50mm") on 35 mm film, which is a diagonal field of view.
void parse_fov(xml::Ctx& ctx, pugi::xml_node n, xml::Props& p) {
  Scene& sc = *ctx.scene;
  const pugi::xml_node fl = p.find("focal_length");
  if (fl && p.has("fov")) ctx.fail(n, "give either 'fov' or 'focal_length', not both");
  if (p.has("fov")) {
    sc.fov = p.get_float("fov", 0);
    if (!(sc.fov > 0 && sc.fov < 180)) ctx.fail(n, "'fov' must be in (0, 180) degrees");
    const pugi::xml_node fa = p.find("fov_axis");
    sc.fov_axis = fa ? ctx.attr(fa, "value") : "x";
    if (sc.fov_axis != "x" && sc.fov_axis != "y" && sc.fov_axis != "diagonal" &&
        sc.fov_axis != "smaller" && sc.fov_axis != "larger")
      ctx.fail(fa, "unknown fov_axis '" + sc.fov_axis + "' (x, y, diagonal, smaller, larger)");
    return;
  }
  std::string f = fl ? ctx.attr(fl, "value") : "50mm";
  if (f.size() > 2 && f.compare(f.size() - 2, 2, "mm") == 0) f.resize(f.size() - 2);
  const double mm = ctx.number(fl ? fl : n, f);
  if (!(mm > 0)) ctx.fail(fl, "'focal_length' must be positive (e.g. \"50mm\")");
  if (p.has("fov_axis")) p.find("fov_axis"), ctx.warn(n, "fov_axis is ignored with a focal length");
  sc.fov = focal_length_to_diagonal_fov(mm);
  sc.fov_axis = "diagonal";
}

void parse_film(xml::Ctx& ctx, pugi::xml_node f) {
  Scene& sc = *ctx.scene;
  const std::string ft = ctx.attr(f, "type");
  if (ft != "hdrfilm") ctx.fail(f, "unknown film plugin \"" + ft + "\" (supported: hdrfilm)");
  xml::check_children(ctx, f, {"rfilter"});
  xml::Props fp(ctx, f);
  sc.width = fp.get_int("width", 768);
  sc.height = fp.get_int("height", 576);
  if (sc.width < 1 || sc.height < 1 || sc.width > 65536 || sc.height > 65536)
    ctx.fail(f, "film size out of range");
  sc.crop_x = fp.get_int("crop_offset_x", 0);
  sc.crop_y = fp.get_int("crop_offset_y", 0);
  sc.crop_width = fp.get_int("crop_width", sc.width);
  sc.crop_height = fp.get_int("crop_height", sc.height);
  if (sc.crop_x < 0 || sc.crop_y < 0 || sc.crop_width < 1 || sc.crop_height < 1 ||
      sc.crop_x + sc.crop_width > sc.width || sc.crop_y + sc.crop_height > sc.height)
    ctx.fail(f, "the crop window (crop_offset_x/y, crop_width/height) must lie inside the film");
  fp.finish();
  for (pugi::xml_node r : f.children("rfilter")) {
    const std::string rt = ctx.attr(r, "type");
    if (rt == "box")
      sc.filter = FilterKind::box;
    else if (rt == "tent")
      sc.filter = FilterKind::tent;
    else if (rt == "gaussian")
      sc.filter = FilterKind::gaussian;
    else
      ctx.fail(r, "unknown rfilter plugin \"" + rt + "\" (supported: box, tent, gaussian)");
    xml::check_children(ctx, r, {});
    xml::Props rp(ctx, r);
    rp.finish({"radius"});
  }
}

// Samplers: ours are independent, stratified and Owen-scrambled Sobol; Mitsuba's
// multijitter, ldsampler and orthogonal (stratified low-discrepancy sets) map onto Sobol.
void parse_sampler(xml::Ctx& ctx, pugi::xml_node s) {
  Scene& sc = *ctx.scene;
  const std::string st = ctx.attr(s, "type");
  if (st == "independent")
    sc.sampler = SamplerKind::independent;
  else if (st == "stratified")
    sc.sampler = SamplerKind::stratified;
  else if (st == "multijitter" || st == "ldsampler" || st == "orthogonal")
    sc.sampler = SamplerKind::sobol;
  else
    ctx.fail(s, "unknown sampler plugin \"" + st +
                    "\" (supported: independent, stratified, multijitter, ldsampler, orthogonal)");
  xml::check_children(ctx, s, {});
  xml::Props sp(ctx, s);
  sc.spp = sp.get_int("sample_count", 4);
  if (sc.spp < 1) ctx.fail(s, "'sample_count' must be at least 1");
  sc.sampler_seed = uint64_t(sp.get_int("seed", 0));
  sp.finish({"strength", "dimension"});
}

// `moment` (Mitsuba's integrator of the first and second moments of a nested one's
// estimates) renders its first nested integrator; the others are ignored with a warning.
void parse_moment(xml::Ctx& ctx, pugi::xml_node n) {
  xml::check_children(ctx, n, {"integrator"});
  xml::Props p(ctx, n);
  p.finish();
  pugi::xml_node first;
  for (pugi::xml_node c : n.children("integrator")) {
    if (!first)
      first = c;
    else
      ctx.warn(c, "<integrator type=\"moment\">: only the first nested integrator is rendered");
  }
  if (!first) ctx.fail(n, "<integrator type=\"moment\"> needs a nested <integrator>");
  ctx.warn(n, "<integrator type=\"moment\">: rendering its nested integrator \"" +
                  ctx.attr(first, "type") + "\" (no second moment)");
  parse_integrator(ctx, first); // declared in parser_sensor.h
}

} // namespace

void parse_sensor(xml::Ctx& ctx, pugi::xml_node n) {
  Scene& sc = *ctx.scene;
  if (++ctx.sensors > 1) ctx.warn(n, "more than one sensor: the last one renders");
  const std::string type = ctx.attr(n, "type");
  if (type == "perspective")
    sc.sensor = SensorKind::perspective;
  else if (type == "orthographic")
    sc.sensor = SensorKind::orthographic;
  else
    ctx.fail(n, "unknown sensor plugin \"" + type + "\" (supported: perspective, orthographic)");
  xml::check_children(ctx, n, {"film", "sampler"});
  xml::Props p(ctx, n);
  sc.camera_to_world = p.get_transform("to_world").value_or(Mat4());
  if (!(std::abs(sc.camera_to_world.det3()) > 0)) ctx.fail(n, "degenerate sensor to_world");
  if (sc.sensor == SensorKind::perspective) parse_fov(ctx, n, p);
  sc.near_clip = p.get_float("near_clip", 1e-2);
  sc.far_clip = p.get_float("far_clip", 1e4);
  if (!(sc.near_clip > 0)) ctx.fail(n, "'near_clip' must be positive");
  if (!(sc.far_clip > sc.near_clip)) ctx.fail(n, "'far_clip' must exceed 'near_clip'");
  p.finish();
  for (pugi::xml_node f : n.children("film")) parse_film(ctx, f);
  for (pugi::xml_node s : n.children("sampler")) parse_sampler(ctx, s);
}

void parse_integrator(xml::Ctx& ctx, pugi::xml_node n) {
  Scene& sc = *ctx.scene;
  const std::string type = ctx.attr(n, "type");
  if (type == "moment") return parse_moment(ctx, n);
  xml::check_children(ctx, n, {});
  xml::Props p(ctx, n);
  if (type == "direct") {
    const int shading = p.get_int("shading_samples", -1);
    sc.emitter_samples = p.get_int("emitter_samples", shading >= 0 ? shading : 1);
    sc.bsdf_samples = p.get_int("bsdf_samples", shading >= 0 ? shading : 1);
    if (sc.emitter_samples < 0 || sc.bsdf_samples < 0)
      ctx.fail(n, "sample counts must be non-negative");
  } else if (type == "path") {
    sc.max_depth = p.get_int("max_depth", -1);
    sc.rr_depth = p.get_int("rr_depth", 5);
    if (sc.max_depth < -1) ctx.fail(n, "'max_depth' must be -1 (infinite) or non-negative");
    if (sc.rr_depth < 1) ctx.fail(n, "'rr_depth' must be at least 1");
  } else {
    ctx.fail(n, "unknown integrator plugin \"" + type +
                    "\" (supported: direct, path, moment; no volumetric, bidirectional, "
                    "differentiable or AOV integrators)");
  }
  sc.integrator = type;
  sc.hide_emitters = p.get_bool("hide_emitters", false);
  const pugi::xml_node ls = p.find("light_sampling");
  if (ls) {
    Map l;
    if (!parse_map(ctx.attr(ls, "value").c_str(), &l))
      ctx.fail(ls, "unknown light_sampling '" + ctx.attr(ls, "value") +
                       "' (cone, parallel, radial or hybrid)");
    sc.light_sampling = l;
  }
  const pugi::xml_node lsel = p.find("light_selection");
  if (lsel) {
    LightSelection l;
    if (!parse_light_selection(ctx.attr(lsel, "value"), &l))
      ctx.fail(lsel, "unknown light_selection '" + ctx.attr(lsel, "value") +
                         "' (all, uniform, power, irradiance, bvh or tree)");
    sc.light_selection = l;
  }
  p.finish();
}

// No <sensor>: Mitsuba's default, a 45 degree perspective camera looking along +z from
// below the scene's bounding box, far enough back to see all of it.
void default_sensor(xml::Ctx& ctx, pugi::xml_node root) {
  Scene& sc = *ctx.scene;
  sc.fov = 45, sc.fov_axis = "x";
  V3 lo(std::numeric_limits<double>::infinity()), hi(-lo.x);
  for (const Shape& s : sc.shapes) {
    if (s.kind == Shape::Kind::sphere)
      lo = vmin(lo, s.center - V3(s.radius)), hi = vmax(hi, s.center + V3(s.radius));
    for (const V3& q : s.positions) lo = vmin(lo, q), hi = vmax(hi, q);
  }
  ctx.warn(root, "no <sensor>: using Mitsuba's default camera (45 degrees, framing the scene)");
  if (!(lo.x <= hi.x)) return;
  const V3 c = 0.5 * (lo + hi), ext = hi - lo;
  const double distance = max_comp(ext) / (2 * std::tan(45 * kPi / 360));
  sc.far_clip = max_comp(ext) * 5 + distance;
  sc.near_clip = distance / 100;
  sc.camera_to_world = Mat4::translate({c.x, c.y, lo.z - distance});
  if (!(sc.near_clip > 0)) sc.near_clip = 1e-2, sc.far_clip = 1e4; // a point-like scene
}

} // namespace nusselt::render
