// core/io/json_reader.h: reading JSON fields with their paths, for one-line errors.
//
// Internal to core/io. A FieldReader walks one JSON object: each read names a field,
// checks its type and range, and remembers the name; finish() then refuses any field
// that was never asked for, so a misspelt field is an error, not a silent default.
#pragma once

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/io/load_error.h"

namespace rs {

using Json = nlohmann::json;

// Where a value sits: the file and the path inside it.
struct JsonPlace {
    std::string file;
    std::string path;  // "" for the document itself
    JsonPlace field(const std::string& name) const;
    JsonPlace index(std::size_t i) const;
    [[noreturn]] void fail(const std::string& what) const;
};

// The ranges numbers are checked at, chosen for the float they become (CONVENTIONS.md):
// a coordinate (positions, the camera, translations, light positions, rotation axes)
// within 1e7, where a float still keeps whole units and products of a few of them stay
// finite; a color or light intensity from 0 to 1000.
inline constexpr double kMaxCoordinate = 1e7;
inline constexpr double kMaxColor = 1e3;

// A piece of JSON text shown in a message: quoted, with anything unprintable as \xNN,
// cut to 40 characters ("... (1000 characters)").
std::string quoted(const std::string& text);

// A whole document; throws LoadError "FILE: malformed JSON: ..." (scenes, lessons).
Json parseJson(const std::string& text, const std::string& file);

// Plain readers for a value at a place.
// A number as a message writes it: the fewest digits that read back as the same double.
std::string formatNumber(double x);

double readNumber(const Json& value, const JsonPlace& place, double lo, double hi);
int readInteger(const Json& value, const JsonPlace& place, int lo, int hi);
std::string readString(const Json& value, const JsonPlace& place);
// A string shown to people (a title, a step's text, a description): at most `maxChars`
// bytes, and no control characters but the newline, so that nothing echoed or drawn
// carries raw escape codes or grows past what a panel can draw.
std::string readText(const Json& value, const JsonPlace& place, std::size_t maxChars);
// How deep a JSON value nests (arrays and objects), counted without recursion; stops
// counting past `limit`.
int nestingDepth(const Json& value, int limit);
// n numbers within a coordinate's range (or lo..hi); also accepts sizes listed in
// alsoAccepted (e.g. 4 for RGBA colors).
std::vector<double> readNumbers(const Json& value, const JsonPlace& place, std::size_t n,
                                std::size_t alsoAccepted = 0, double lo = -kMaxCoordinate,
                                double hi = kMaxCoordinate);
glm::vec3 readColor(const Json& value, const JsonPlace& place);  // 3 or 4 numbers, 0..kMaxColor
const Json& readArray(const Json& value, const JsonPlace& place, std::size_t minSize = 0);
std::string describe(const Json& value);  // "a string", "the number 3", ...

class FieldReader {
public:
    FieldReader(const Json& object, JsonPlace place);
    bool has(const std::string& name);  // and marks the field as known
    const Json& get(const std::string& name);
    JsonPlace place(const std::string& name) const { return place_.field(name); }
    const JsonPlace& here() const { return place_; }
    double number(const std::string& name, double fallback, double lo, double hi);
    bool boolean(const std::string& name, bool fallback);  // true or false, nothing else
    int integer(const std::string& name, int fallback, int lo, int hi);
    glm::vec3 vec3(const std::string& name, glm::vec3 fallback);
    glm::vec3 color(const std::string& name, glm::vec3 fallback);
    std::string choice(const std::string& name, const std::string& fallback,
                       const std::vector<std::string>& allowed);
    void finish() const;  // throws LoadError on the first field never asked for

private:
    const Json& object_;
    JsonPlace place_;
    std::set<std::string> known_;
};

}  // namespace rs
