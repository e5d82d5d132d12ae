// core/io/json_reader.cpp: typed, range-checked reads with field paths.
#include "core/io/json_reader.h"

#include <cctype>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace rs {

std::string quoted(const std::string& text) {
    constexpr std::size_t kShown = 40;
    std::string out = "\"";
    for (std::size_t i = 0; i < text.size() && i < kShown; ++i) {
        unsigned char c = static_cast<unsigned char>(text[i]);
        if (c == '"' || c == '\\') out += '\\', out += char(c);
        else if (c >= 32 && c < 127) out += char(c);
        else {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", c);
            out += hex;
        }
    }
    out += "\"";
    if (text.size() > kShown) out += "... (" + std::to_string(text.size()) + " characters)";
    return out;
}

JsonPlace JsonPlace::field(const std::string& name) const {
    // A name made of plain letters, digits and _ as it is; any other quoted.
    bool plain = !name.empty() && name.size() <= 40;
    for (char c : name) plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    std::string shown = plain ? name : quoted(name);
    return {file, path.empty() ? shown : path + "." + shown};
}

JsonPlace JsonPlace::index(std::size_t i) const {
    return {file, path + "[" + std::to_string(i) + "]"};
}

void JsonPlace::fail(const std::string& what) const {
    throw LoadError(file + ": " + (path.empty() ? "the document" : path) + ": " + what);
}

std::string describe(const Json& value) {
    switch (value.type()) {
        case Json::value_t::null: return "null";
        case Json::value_t::boolean: return value.get<bool>() ? "true" : "false";
        case Json::value_t::string: return "the string " + quoted(value.get<std::string>());
        case Json::value_t::array: return "an array of " + std::to_string(value.size());
        case Json::value_t::object: return "an object";
        default: return "the number " + value.dump();
    }
}

std::string formatNumber(double x) {
    // The fewest digits that read back as x: 170.0001 is not "170", 1000001 not "1e+06".
    char text[32];
    for (int digits = 6; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, x);
        if (std::strtod(text, nullptr) == x) break;
    }
    return text;
}

double readNumber(const Json& value, const JsonPlace& place, double lo, double hi) {
    if (!value.is_number()) place.fail("expected a number, got " + describe(value));
    double x = value.get<double>();
    if (!std::isfinite(x)) place.fail("expected a finite number, got " + value.dump());
    if (x < lo || x > hi)
        place.fail("expected a number from " + formatNumber(lo) + " to " + formatNumber(hi) +
                   ", got " + formatNumber(x));
    return x;
}

int readInteger(const Json& value, const JsonPlace& place, int lo, int hi) {
    if (!value.is_number_integer())
        place.fail("expected a whole number, got " + describe(value));
    // Said as it was written (an unsigned 2^64 - 1 is not "-1"), then checked as what it is.
    std::string range = "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                        ", got " + value.dump();
    if (value.is_number_unsigned()) {
        std::uint64_t x = value.get<std::uint64_t>();
        if (x > std::uint64_t(hi) || std::int64_t(x) < lo) place.fail(range);
        return int(value.get<std::uint64_t>());
    }
    std::int64_t x = value.get<std::int64_t>();
    if (x < lo || x > hi) place.fail(range);
    return int(x);
}

std::string readString(const Json& value, const JsonPlace& place) {
    if (!value.is_string()) place.fail("expected a string, got " + describe(value));
    return value.get<std::string>();
}

std::string readText(const Json& value, const JsonPlace& place, std::size_t maxChars) {
    std::string text = readString(value, place);
    if (text.size() > maxChars)
        place.fail("is " + std::to_string(text.size()) + " characters long; at most " + std::to_string(maxChars) + " here");
    for (std::size_t i = 0; i < text.size(); ++i) {
        unsigned char c = static_cast<unsigned char>(text[i]);
        if ((c < 0x20 && c != '\n') || c == 0x7f)
            place.fail("holds a control character (code " + std::to_string(int(c)) + ") at character " + std::to_string(i + 1));
    }
    return text;
}

int nestingDepth(const Json& value, int limit) {
    std::vector<std::pair<const Json*, int>> open{{&value, 1}};
    int deepest = 0;
    while (!open.empty()) {
        auto [v, depth] = open.back();
        open.pop_back();
        if (!v->is_structured()) continue;
        deepest = std::max(deepest, depth);
        if (deepest > limit) return deepest;
        for (const Json& child : *v) open.push_back({&child, depth + 1});
    }
    return deepest;
}

const Json& readArray(const Json& value, const JsonPlace& place, std::size_t minSize) {
    if (!value.is_array()) place.fail("expected an array, got " + describe(value));
    if (value.size() < minSize)
        place.fail("expected at least " + std::to_string(minSize) + " entries, got " +
                   std::to_string(value.size()));
    return value;
}

std::vector<double> readNumbers(const Json& value, const JsonPlace& place, std::size_t n,
                                std::size_t alsoAccepted, double lo, double hi) {
    std::string sizes = std::to_string(n) + (alsoAccepted ? " or " + std::to_string(alsoAccepted) : "");
    if (!value.is_array() || (value.size() != n && (!alsoAccepted || value.size() != alsoAccepted)))
        place.fail("expected an array of " + sizes + " numbers, got " + describe(value));
    std::vector<double> out;
    for (std::size_t i = 0; i < value.size(); ++i)
        out.push_back(readNumber(value[i], place.index(i), lo, hi));
    return out;
}

glm::vec3 readColor(const Json& value, const JsonPlace& place) {
    std::vector<double> c = readNumbers(value, place, 3, 4, -HUGE_VAL, HUGE_VAL);
    for (std::size_t i = 0; i < c.size(); ++i)
        if (c[i] < 0 || c[i] > kMaxColor)
            place.index(i).fail("expected a color component from 0 to " + formatNumber(kMaxColor) + ", got " +
                                formatNumber(c[i]));
    return glm::vec3(c[0], c[1], c[2]);  // an alpha, if given, is read and not used
}

FieldReader::FieldReader(const Json& object, JsonPlace place) : object_(object), place_(std::move(place)) {
    if (!object_.is_object()) place_.fail("expected an object, got " + describe(object_));
}

bool FieldReader::has(const std::string& name) {
    known_.insert(name);
    return object_.contains(name);
}

const Json& FieldReader::get(const std::string& name) {
    if (!has(name)) place_.fail("missing the required field \"" + name + "\"");
    return object_.at(name);
}

double FieldReader::number(const std::string& name, double fallback, double lo, double hi) {
    return has(name) ? readNumber(object_.at(name), place(name), lo, hi) : fallback;
}

int FieldReader::integer(const std::string& name, int fallback, int lo, int hi) {
    return has(name) ? readInteger(object_.at(name), place(name), lo, hi) : fallback;
}

glm::vec3 FieldReader::vec3(const std::string& name, glm::vec3 fallback) {
    if (!has(name)) return fallback;
    std::vector<double> v = readNumbers(object_.at(name), place(name), 3);
    return glm::vec3(v[0], v[1], v[2]);
}

glm::vec3 FieldReader::color(const std::string& name, glm::vec3 fallback) {
    return has(name) ? readColor(object_.at(name), place(name)) : fallback;
}

std::string FieldReader::choice(const std::string& name, const std::string& fallback,
                                const std::vector<std::string>& allowed) {
    if (!has(name)) return fallback;
    std::string value = readString(object_.at(name), place(name));
    std::string list;
    for (const auto& a : allowed) {
        if (a == value) return value;
        list += (list.empty() ? "" : ", ") + a;
    }
    place(name).fail("expected one of " + list + ", got " + rs::quoted(value));
}

bool FieldReader::boolean(const std::string& name, bool fallback) {
    if (!has(name)) return fallback;
    const Json& v = get(name);
    if (!v.is_boolean()) place(name).fail("expected true or false, got " + describe(v));
    return v.get<bool>();
}

void FieldReader::finish() const {
    for (const auto& item : object_.items())
        if (!known_.count(item.key())) {
            std::string list;
            for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
            place_.field(item.key()).fail("unknown field; expected one of: " + list);
        }
}

Json parseJson(const std::string& text, const std::string& file) {
    try {
        return Json::parse(text);
    } catch (const Json::exception& e) {
        // Syntax errors, and numbers too large for a double (1e999: JSON has no infinity or NaN).
        std::string what = e.what();
        auto at = what.find("] ");
        throw LoadError(file + ": malformed JSON: " + (at == std::string::npos ? what : what.substr(at + 2)));
    }
}

}  // namespace rs
