// Keywords to a KeywordModel (keyword_model.hpp): geometry, parts, sections, sets and control
// cards are read here; materials and conditions are kept for the deck writer.
#include <algorithm>
#include <set>

#include "keyword_model.hpp"

namespace hvi::convert {

namespace {

const std::vector<Field> kCornerFields = {{"N1"}, {"N2"}, {"N3"}, {"N4"}, {"N5"},
                                         {"N6"}, {"N7"}, {"N8"}, {"N9"}, {"N10"}};

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// "*MAT_ELASTIC_TITLE" -> "*MAT_ELASTIC" without its title card.
Keyword without_title(const Keyword& k) {
  const std::string suffix = "_TITLE";
  if (k.name.size() <= suffix.size() || k.name.compare(k.name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return k;
  Keyword out = k;
  out.name.resize(k.name.size() - suffix.size());
  if (!out.cards.empty()) out.cards.erase(out.cards.begin());
  return out;
}

class Gatherer {
 public:
  explicit Gatherer(const Units& units) { model_.units = units; }

  void add(const Keyword& raw) {
    const Keyword k = without_title(raw);
    const std::string& n = k.name;
    if (n == "*KEYWORD" || n == "*COMMENT") return;
    if (n == "*TITLE") {
      if (!k.cards.empty()) model_.title = k.cards[0].text;
    } else if (n == "*NODE") {
      nodes(k);
    } else if (n == "*ELEMENT_SOLID") {
      solids(k);
    } else if (starts_with(n, "*ELEMENT_SOLID")) {
      throw InputError(k.where, n, "is not supported: only *ELEMENT_SOLID with 8-node hexahedra");
    } else if (n == "*ELEMENT_SPH") {
      sph(k);
    } else if (n == "*PART") {
      part(raw);
    } else if (starts_with(n, "*PART")) {
      throw InputError(k.where, n, "is not supported: only *PART");
    } else if (n == "*SECTION_SOLID") {
      solid_section(k);
    } else if (n == "*SECTION_SPH") {
      sph_section(k);
    } else if (starts_with(n, "*MAT_")) {
      by_id(k, model_.materials, "MID");
    } else if (starts_with(n, "*EOS_")) {
      by_id(k, model_.eos, "EOSID");
    } else if (n == "*HOURGLASS") {
      by_id(k, model_.hourglass, "HGID");
    } else if (n == "*SET_NODE_LIST" || n == "*SET_NODE") {
      set(k, model_.node_sets);
    } else if (n == "*SET_PART_LIST" || n == "*SET_PART") {
      set(k, model_.part_sets);
    } else if (starts_with(n, "*SET_")) {
      throw InputError(k.where, n, "is not supported: only *SET_NODE_LIST and *SET_PART_LIST");
    } else if (n == "*INITIAL_VELOCITY_GENERATION") {
      model_.initial_velocities.push_back(k);
    } else if (n == "*BOUNDARY_SPC_SET") {
      model_.spcs.push_back(k);
    } else if (starts_with(n, "*RIGIDWALL_PLANAR")) {
      if (n != "*RIGIDWALL_PLANAR")
        throw InputError(k.where, n, "is not supported: only the infinite, fixed *RIGIDWALL_PLANAR");
      model_.walls.push_back(k);
    } else if (n == "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE" || n == "*CONTACT_SURFACE_TO_SURFACE" ||
               n == "*CONTACT_AUTOMATIC_NODES_TO_SURFACE" || n == "*CONTACT_NODES_TO_SURFACE") {
      model_.contacts.push_back(k);
    } else if (n == "*CONTACT_TIED_NODES_TO_SURFACE_OFFSET") {
      model_.ties.push_back(k);
    } else if (starts_with(n, "*CONTACT_")) {
      throw InputError(k.where, n,
                       "is not supported: *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE (and its nodes-to-surface and "
                       "non-automatic forms) and *CONTACT_TIED_NODES_TO_SURFACE_OFFSET are");
    } else if (n == "*INITIAL_DETONATION") {
      model_.detonations.push_back(k);
    } else if (n == "*CONTROL_TERMINATION") {
      const CardFields c(k, 0, {{"ENDTIM", Dim::Time}}, model_.units);
      if (!(c.number("ENDTIM") > 0)) c.fail("ENDTIM", "must be positive (hvi runs to an end time)");
      model_.end_time = c.number("ENDTIM");
    } else if (n == "*CONTROL_TIMESTEP") {
      const CardFields c(k, 0, {{"DTINIT", Dim::Time}, {"TSSFAC"}}, model_.units);
      if (c.given("TSSFAC") && c.number("TSSFAC") != 0.0) {
        if (!(c.number("TSSFAC") > 0 && c.number("TSSFAC") <= 1)) c.fail("TSSFAC", "must lie in (0, 1]");
        model_.cfl = c.number("TSSFAC");
      }
    } else if (n == "*DATABASE_BINARY_D3PLOT") {
      const CardFields c(k, 0, {{"DT", Dim::Time}}, model_.units);
      if (!(c.number("DT") > 0)) c.fail("DT", "must be positive: the time between field outputs");
      model_.output_interval = c.number("DT");
    } else {
      model_.warnings.push_back(k.where.file + ":" + std::to_string(k.where.line) + ": warning: " + n +
                                " is not converted (hvi has no use for it); ignored");
    }
  }

  KeywordModel finish() && {
    for (const auto& [id, part] : model_.parts)
      if (!model_.sections.count(part.section))
        throw InputError(part.where, "*PART SECID", "section " + std::to_string(part.section) + " is not defined");
    return std::move(model_);
  }

 private:
  void nodes(const Keyword& k) {
    for (std::size_t c = 0; c < k.cards.size(); ++c) {
      const CardFields f(k, c, {{"NID"}, {"X", Dim::Length}, {"Y", Dim::Length}, {"Z", Dim::Length}}, model_.units,
                         {8, 16});
      const std::int64_t id = f.integer("NID", -1);
      if (id <= 0) f.fail("NID", "a node needs a positive id");
      if (model_.nodes.count(id))
        f.fail("NID", "node " + std::to_string(id) + " is defined twice (first at line " +
                          std::to_string(model_.node_where[id].line) + ")");
      model_.nodes[id] = {f.number("X"), f.number("Y"), f.number("Z")};
      model_.node_where[id] = f.where();
    }
  }

  // One card "EID PID N1..N8", or "EID PID" and the nodes on the next card.
  void solids(const Keyword& k) {
    std::vector<Field> names{{"EID"}, {"PID"}};
    names.insert(names.end(), kCornerFields.begin(), kCornerFields.end());
    for (std::size_t c = 0; c < k.cards.size(); ++c) {
      const CardFields head(k, c, names, model_.units, {8});
      Solid solid;
      solid.id = head.integer("EID", -1);
      solid.part = head.integer("PID", -1);
      if (solid.id <= 0) head.fail("EID", "an element needs a positive id");
      if (solid.part <= 0) head.fail("PID", "an element needs a positive part id");
      if (!head.given("N1")) {
        if (c + 1 >= k.cards.size()) head.fail("N1", "element " + std::to_string(solid.id) + " has no node card");
        ++c;
        read_corners(CardFields(k, c, kCornerFields, model_.units, {8}), solid);
      } else {
        read_corners(head, solid);
      }
      model_.solids.push_back(solid);
    }
  }

  void read_corners(const CardFields& f, Solid& solid) {
    for (int n = 0; n < 8; ++n) {
      const std::string& name = kCornerFields[n].name;
      solid.nodes[n] = f.integer(name, 0);
      if (solid.nodes[n] <= 0) f.fail(name, "element " + std::to_string(solid.id) + " needs 8 nodes");
    }
    for (const std::string name : {"N9", "N10"})
      if (f.integer(name, 0) != 0) f.fail(name, "more than 8 nodes: only 8-node hexahedra are supported");
    const std::set<std::int64_t> distinct(solid.nodes.begin(), solid.nodes.end());
    if (distinct.size() != 8)
      f.fail("N1", "element " + std::to_string(solid.id) +
                       " repeats a node (a wedge or tetrahedron): only 8-node hexahedra are supported");
  }

  void sph(const Keyword& k) {
    for (std::size_t c = 0; c < k.cards.size(); ++c) {
      const CardFields f(k, c, {{"NID"}, {"PID"}, {"MASS", Dim::Mass}}, model_.units, {8, 8, 16});
      SphParticle p{f.integer("NID", -1), f.integer("PID", -1), f.number("MASS", 0.0)};
      if (p.node <= 0) f.fail("NID", "a particle needs its node's positive id");
      if (p.part <= 0) f.fail("PID", "a particle needs a positive part id");
      if (!(p.mass > 0)) f.fail("MASS", "a particle needs a positive mass");
      model_.particles.push_back(p);
    }
  }

  // *PART: a heading card, then "PID SECID MID EOSID HGID"; several parts may follow in pairs.
  void part(const Keyword& k) {
    for (std::size_t c = 0; c < k.cards.size(); c += 2) {
      if (c + 1 >= k.cards.size()) throw InputError(k.cards[c].where, "*PART", "a heading card without its PID card");
      const CardFields f(k, c + 1, {{"PID"}, {"SECID"}, {"MID"}, {"EOSID"}, {"HGID"}}, model_.units);
      Part part{f.integer("PID", -1), f.integer("SECID", -1), f.integer("MID", -1), f.integer("EOSID", 0),
                f.integer("HGID", 0), k.cards[c].text, f.where()};
      if (part.id <= 0) f.fail("PID", "a part needs a positive id");
      if (part.section <= 0) f.fail("SECID", "a part needs a section");
      if (part.material <= 0) f.fail("MID", "a part needs a material");
      if (model_.parts.count(part.id)) f.fail("PID", "part " + std::to_string(part.id) + " is defined twice");
      model_.parts[part.id] = part;
    }
    if (k.cards.empty()) throw InputError(k.where, "*PART", "has no cards");
  }

  void solid_section(const Keyword& k) {
    const CardFields f(k, 0, {{"SECID"}, {"ELFORM"}, {"AET"}}, model_.units);
    Section s;
    s.element_form = static_cast<int>(f.integer("ELFORM", 1));
    if (s.element_form != 1 && s.element_form != 2)
      f.fail("ELFORM", "ELFORM " + std::to_string(s.element_form) +
                           " is not supported: 1 (one-point, hvi's one_point) or 2 (selective reduced, hvi's bbar)");
    s.where = f.where();
    add_section(f, s);
  }

  void sph_section(const Keyword& k) {
    const CardFields f(k, 0, {{"SECID"}, {"CSLH"}, {"HMIN"}, {"HMAX"}, {"SPHINI", Dim::Length}}, model_.units);
    Section s;
    s.sph = true;
    s.cslh = f.number("CSLH", 1.2);
    if (!(s.cslh > 0)) f.fail("CSLH", "must be positive");
    s.initial_h = f.number("SPHINI", 0.0);
    if (s.initial_h < 0) f.fail("SPHINI", "must not be negative");
    s.where = f.where();
    add_section(f, s);
  }

  void add_section(const CardFields& f, const Section& s) {
    const std::int64_t id = f.integer("SECID", -1);
    if (id <= 0) f.fail("SECID", "a section needs a positive id");
    if (model_.sections.count(id)) f.fail("SECID", "section " + std::to_string(id) + " is defined twice");
    model_.sections[id] = s;
  }

  void by_id(const Keyword& k, std::map<std::int64_t, Keyword>& into, const std::string& field) {
    const CardFields f(k, 0, {{field}}, model_.units);
    const std::int64_t id = f.integer(field, -1);
    if (id <= 0) f.fail(field, "needs a positive id");
    if (into.count(id)) f.fail(field, k.name + " " + std::to_string(id) + " is defined twice");
    into[id] = k;
  }

  void set(const Keyword& k, std::map<std::int64_t, std::vector<std::int64_t>>& into) {
    const CardFields f(k, 0, {{"SID"}}, model_.units);
    const std::int64_t id = f.integer("SID", -1);
    if (id <= 0) f.fail("SID", "a set needs a positive id");
    if (into.count(id)) f.fail("SID", k.name + " " + std::to_string(id) + " is defined twice");
    into[id] = integer_list(k, 1, 10);
    model_.set_where[id] = k.where;
  }

  KeywordModel model_;
};

}  // namespace

KeywordModel gather_keywords(const std::vector<Keyword>& keywords, const Units& units) {
  Gatherer g(units);
  for (const Keyword& k : keywords) g.add(k);
  return std::move(g).finish();
}

}  // namespace hvi::convert
