// The scene parser's textured and new emitters (internal): the area emitter's radiance (a
// value or a texture), `spot` and `envmap`, with Mitsuba 3's parameters and defaults.
#pragma once
#include <string>
#include <vector>

#include "parser_texture.h"

namespace nusselt::render {

// radiance of <emitter type="area"> nested in shape s.
void parse_area_radiance(xml::Ctx& ctx, xml::Props& p, pugi::xml_node n, const Shape& s,
                         Emitter* e);
// spot and envmap; false for any other type.
bool parse_emitter_plugin(xml::Ctx& ctx, xml::Props& p, pugi::xml_node n, const std::string& type,
                          Emitter* e);
// The parameters of an emitter type that may be textures.
std::vector<std::string> emitter_texture_params(const std::string& type);

} // namespace nusselt::render
