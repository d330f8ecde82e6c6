// The scene parser's sensor and integrator (internal): <sensor> with its <film> and
// <sampler>, Mitsuba's default camera when there is none, and <integrator>.
#pragma once
#include <pugixml.hpp>

#include "parser_xml.h"

namespace nusselt::render {

void parse_sensor(xml::Ctx& ctx, pugi::xml_node n);
// No <sensor> in the scene (called once the shapes are known).
void default_sensor(xml::Ctx& ctx, pugi::xml_node root);
void parse_integrator(xml::Ctx& ctx, pugi::xml_node n);

} // namespace nusselt::render
