// core/io/obj.cpp: a small OBJ reader.
#include "core/io/obj.h"

#include <cmath>
#include <sstream>

#include "core/io/files.h"
#include "core/io/load_error.h"

namespace rs {

namespace {

struct ObjData {
    std::vector<glm::vec3> v, vn;
    std::vector<glm::vec2> vt;
};

// Turns a 1-based (or negative, counted from the end) OBJ index into a 0-based one.
int resolveIndex(const std::string& token, std::size_t count, const std::string& where) {
    std::size_t used = 0;
    long index = 0;
    try {
        index = std::stol(token, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != token.size() || index == 0) throw LoadError(where + ": bad index \"" + token + "\"");
    long resolved = index > 0 ? index - 1 : long(count) + index;
    if (resolved < 0 || resolved >= long(count))
        throw LoadError(where + ": index " + token + " is out of range (" + std::to_string(count) + " defined)");
    return int(resolved);
}

std::vector<float> readFloats(std::istringstream& line, int n, const std::string& where) {
    std::vector<float> out(n);
    for (float& x : out)
        if (!(line >> x) || !std::isfinite(x)) throw LoadError(where + ": expected " + std::to_string(n) + " finite numbers");
    return out;
}

// The four forms a face corner may take in an OBJ file.
enum class CornerForm { v, vVt, vVn, vVtVn };
const char* kCornerForms = "v, v/vt, v//vn or v/vt/vn";

struct Corner {
    CornerForm form = CornerForm::v;
    std::string v, vt, vn;  // the index fields (empty where the form has none)
};

// One corner such as "7", "7/3", "7//2" or "7/3/2"; anything else ("7/", "7/3/",
// "/3", "7///2") is refused.
Corner splitCorner(const std::string& text, const std::string& where) {
    std::string fields[3];
    int slashes = 0;
    for (char ch : text) {
        if (ch == '/') {
            if (++slashes > 2) break;
        } else {
            fields[slashes] += ch;
        }
    }
    Corner c{CornerForm::v, fields[0], fields[1], fields[2]};
    bool ok = !c.v.empty();
    if (slashes == 1) c.form = CornerForm::vVt, ok = ok && !c.vt.empty();
    if (slashes == 2) {
        c.form = c.vt.empty() ? CornerForm::vVn : CornerForm::vVtVn;
        ok = ok && !c.vn.empty();
    }
    if (slashes > 2 || !ok)
        throw LoadError(where + ": corner \"" + text + "\": expected " + kCornerForms + " with no empty index");
    return c;
}

// A face: its corners, all of one form. Plain corners (v) index the shared vertex list;
// corners with vt or vn become vertices of their own, with their texture coordinates
// and normals.
CornerForm readFace(std::istringstream& line, const ObjData& data, Mesh& mesh, const std::string& where) {
    std::vector<int> face;
    std::string text;
    CornerForm form = CornerForm::v;
    while (line >> text) {
        Corner c = splitCorner(text, where);
        if (face.empty()) form = c.form;
        else if (c.form != form)
            throw LoadError(where + ": corner \"" + text + "\" has another form than the face's first corner (" +
                            kCornerForms + ", one form for every corner of a face)");
        int v = resolveIndex(c.v, data.v.size(), where);
        if (form == CornerForm::v) { face.push_back(v); continue; }
        mesh.positions.push_back(data.v[v]);
        if (!c.vt.empty()) mesh.texcoords.push_back(data.vt[resolveIndex(c.vt, data.vt.size(), where)]);
        if (!c.vn.empty()) mesh.normals.push_back(data.vn[resolveIndex(c.vn, data.vn.size(), where)]);
        face.push_back(int(mesh.positions.size()) - 1);
    }
    if (face.size() < 3) throw LoadError(where + ": a face needs at least 3 corners");
    mesh.faces.push_back(face);
    return form;
}

}  // namespace

Mesh parseObj(const std::string& text, const std::string& file) {
    ObjData data;
    Mesh mesh;
    bool sharedVertices = false, ownVertices = false;
    std::istringstream in(text);
    std::string raw;
    for (int number = 1; std::getline(in, raw); ++number) {
        std::string where = file + ": line " + std::to_string(number);
        std::istringstream line(raw);
        std::string keyword;
        if (!(line >> keyword) || keyword[0] == '#') continue;
        if (keyword == "v") {
            std::vector<float> p = readFloats(line, 3, where);
            data.v.push_back({p[0], p[1], p[2]});
        } else if (keyword == "vn") {
            std::vector<float> p = readFloats(line, 3, where);
            if (p[0] == 0 && p[1] == 0 && p[2] == 0) throw LoadError(where + ": a normal vn must not be zero");
            data.vn.push_back({p[0], p[1], p[2]});
        } else if (keyword == "vt") {
            std::vector<float> p = readFloats(line, 2, where);
            data.vt.push_back({p[0], p[1]});
        } else if (keyword == "f") {
            // Plain "f 1 2 3" faces share the v list; v/vt/vn corners get their own vertices.
            (readFace(line, data, mesh, where) == CornerForm::v ? sharedVertices : ownVertices) = true;
            if (sharedVertices && ownVertices)
                throw LoadError(where + ": mixes plain \"f 1 2 3\" faces with v/vt/vn faces");
        }
    }
    if (sharedVertices) mesh.positions = data.v;
    if (mesh.faces.empty()) throw LoadError(file + ": no faces (f lines) in the OBJ file");
    if (!mesh.texcoords.empty() && mesh.texcoords.size() != mesh.positions.size())
        throw LoadError(file + ": some face corners have texture coordinates and some do not");
    if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size())
        throw LoadError(file + ": some face corners have normals and some do not");
    return mesh;
}

Mesh loadObj(const std::string& path) { return parseObj(readTextFile(path, "mesh"), path); }

}  // namespace rs
