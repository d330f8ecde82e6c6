// <emitter type="spot|envmap">, and the area emitter's textured radiance.
#include "parser_emitter.h"

#include <cmath>

namespace nusselt::render {

void parse_area_radiance(xml::Ctx& ctx, xml::Props& p, pugi::xml_node n, const Shape& s,
                         Emitter* e) {
  e->texture = texture_param(ctx, p, n, "radiance", Rgb(1), &e->radiance);
  if (e->texture < 0) return;
  if (s.kind == Shape::Kind::sphere)
    ctx.fail(n, "a textured area emitter on a sphere is not supported (use a mesh)");
  e->radiance = ctx.scene->textures[size_t(e->texture)].mean(); // for power and weights
}

bool parse_emitter_plugin(xml::Ctx& ctx, xml::Props& p, pugi::xml_node n, const std::string& type,
                          Emitter* e) {
  if (type == "spot") {
    e->kind = Emitter::Kind::spot;
    e->intensity = p.get_rgb("intensity", Rgb(1));
    const double cutoff = p.get_float("cutoff_angle", 20);
    const double beam = p.get_float("beam_width", cutoff * 3 / 4);
    if (!(cutoff > 0 && cutoff <= 180)) ctx.fail(n, "'cutoff_angle' must be in (0, 180] degrees");
    if (!(beam >= 0 && beam <= cutoff)) ctx.fail(n, "'beam_width' must be in [0, cutoff_angle]");
    e->cutoff = cutoff * kPi / 180, e->beam = beam * kPi / 180;
    e->to_world = p.get_transform("to_world").value_or(Mat4());
    e->position = e->to_world.point(V3(0));
    Rgb unused;
    e->texture = texture_param(ctx, p, n, "texture", Rgb(1), &unused);
    if (p.has("texture")) ctx.fail(n, "the spot's 'texture' must be a <texture>");
    return true;
  }
  if (type == "envmap") {
    e->kind = Emitter::Kind::envmap;
    Texture t;
    load_image_param(ctx, p, n, false, &t);
    if (t.width < 2 || t.height < 3)
      ctx.fail(n, "the environment map must be at least 2 x 3 pixels (as Mitsuba's)");
    ctx.scene->textures.push_back(std::move(t));
    e->texture = int(ctx.scene->textures.size()) - 1;
    e->scale = p.get_float("scale", 1);
    if (!(e->scale >= 0) || !std::isfinite(e->scale)) ctx.fail(n, "'scale' must be >= 0");
    e->to_world = p.get_transform("to_world").value_or(Mat4());
    e->radiance = e->scale * ctx.scene->textures[size_t(e->texture)].mean(); // for power
    return true;
  }
  return false;
}

std::vector<std::string> emitter_texture_params(const std::string& type) {
  if (type == "area") return {"radiance"};
  if (type == "spot") return {"texture"};
  return {};
}

} // namespace nusselt::render
