// index.html of a report, built from its results.json content alone (so every number in
// the page is one of results.json). Plain HTML/CSS/JS, no network resources.
#pragma once
#include <string>

#include "report/json.h"

namespace nusselt::report {

std::string build_html(const Json& results);

// HTML-escaped text.
std::string html_escape(const std::string& s);

} // namespace nusselt::report
