// core/io/json_reader.cpp: typed, range-checked reads with field paths.
#include "core/io/json_reader.h"

#include <cmath>
#include <sstream>

namespace rs {

JsonPlace JsonPlace::field(const std::string& name) const {
    return {file, path.empty() ? name : path + "." + name};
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
        case Json::value_t::string: return "the string " + value.dump();
        case Json::value_t::array: return "an array of " + std::to_string(value.size());
        case Json::value_t::object: return "an object";
        default: return "the number " + value.dump();
    }
}

namespace {
std::string formatNumber(double x) {
    std::ostringstream out;
    out << x;
    return out.str();
}
}  // namespace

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
    long long x = value.get<long long>();
    if (x < lo || x > hi)
        place.fail("expected a whole number from " + std::to_string(lo) + " to " +
                   std::to_string(hi) + ", got " + std::to_string(x));
    return int(x);
}

std::string readString(const Json& value, const JsonPlace& place) {
    if (!value.is_string()) place.fail("expected a string, got " + describe(value));
    return value.get<std::string>();
}

const Json& readArray(const Json& value, const JsonPlace& place, std::size_t minSize) {
    if (!value.is_array()) place.fail("expected an array, got " + describe(value));
    if (value.size() < minSize)
        place.fail("expected at least " + std::to_string(minSize) + " entries, got " +
                   std::to_string(value.size()));
    return value;
}

std::vector<double> readNumbers(const Json& value, const JsonPlace& place, std::size_t n,
                                std::size_t alsoAccepted) {
    std::string sizes = std::to_string(n) + (alsoAccepted ? " or " + std::to_string(alsoAccepted) : "");
    if (!value.is_array() || (value.size() != n && (!alsoAccepted || value.size() != alsoAccepted)))
        place.fail("expected an array of " + sizes + " numbers, got " + describe(value));
    std::vector<double> out;
    for (std::size_t i = 0; i < value.size(); ++i)
        out.push_back(readNumber(value[i], place.index(i), -HUGE_VAL, HUGE_VAL));
    return out;
}

glm::vec3 readColor(const Json& value, const JsonPlace& place) {
    std::vector<double> c = readNumbers(value, place, 3, 4);
    for (std::size_t i = 0; i < c.size(); ++i)
        if (c[i] < 0) place.index(i).fail("expected a color component >= 0, got " + formatNumber(c[i]));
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
    place(name).fail("expected one of " + list + ", got \"" + value + "\"");
}

void FieldReader::finish() const {
    for (const auto& item : object_.items())
        if (!known_.count(item.key())) {
            std::string list;
            for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
            place_.field(item.key()).fail("unknown field; expected one of: " + list);
        }
}

}  // namespace rs
