// app/cli/record_json.h: timeline records and shading terms as JSON, with the field names
// docs/trace-format.md documents (the notes' names: ybott, ytop, xleft, colorinc, ...).
#pragma once

#include <nlohmann/json.hpp>

#include "core/shading/shading.h"
#include "core/record/records.h"

namespace rs::cli {

using Json = nlohmann::ordered_json;

Json toJson(glm::vec2 v);
Json toJson(glm::vec3 v);
Json toJson(glm::vec4 v);
Json toJson(const VertexRecord& r);
Json toJson(const ProjectionRecord& r);
Json toJson(const PolygonRecord& r);
Json toJson(const ScanlineRecord& r);
Json scanlineJson(const ScanlineRecord& r);  // the fields every scan line has
const char* steppingName(TextureStepping s);
Json toJson(const PixelRecord& r);
Json toJson(const FragmentRecord& f);  // a pixel's fragment record: its values by slot, and what the fragment step made
Json toJson(const Shading& s);

}  // namespace rs::cli
