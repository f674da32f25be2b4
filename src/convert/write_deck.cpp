// A gathered keyword model as an hvi deck (convert_command.hpp, docs/convert.md): one [[body]] per
// *PART, its geometry in a file of its own, and the conditions as hvi's entries.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

#include "hvi/convert/convert_command.hpp"
#include "keyword_model.hpp"
#include "material_toml.hpp"

namespace hvi::convert {

namespace {

std::string vec(const Vec3& v) {
  return "[" + toml_number(v[0]) + ", " + toml_number(v[1]) + ", " + toml_number(v[2]) + "]";
}

// A length the converter derives (a quotient, a mean) to 12 digits: SPHINI 1.04e-3 over CSLH 1.3 is
// the spacing 0.0008 the analyst meant, not 0.0007999999999999999.
double derived(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", value);
  return std::strtod(text, nullptr);
}

std::string where_text(const SourceLocation& w) { return w.file + ":" + std::to_string(w.line); }

Units units_named(const std::string& name) {
  // Powers of ten of m, s, kg: the LS-DYNA manual's consistent systems.
  if (name == "m-s-kg") return {0, 0, 0};
  if (name == "mm-ms-kg") return {-3, -3, 0};  // kN, GPa
  if (name == "mm-s-t") return {-3, 0, 3};     // N, MPa
  if (name == "mm-ms-g") return {-3, -3, -3};  // N, MPa
  if (name == "cm-us-g") return {-2, -6, -3};  // 1e7 N, Mbar
  throw InputError({"command line", 0, 0}, "--units",
                   "unknown unit system '" + name + "': m-s-kg, mm-ms-kg, mm-s-t, mm-ms-g or cm-us-g");
}

struct BodyInfo {
  std::string name;
  bool sph = false;
  double spacing = 0.0;
  std::vector<std::int64_t> nodes;  // the part's nodes (FE) or particles' nodes (SPH)
};

class DeckWriter {
 public:
  DeckWriter(const KeywordModel& model, std::string source, std::string stem, std::string units)
      : m_(model), source_(std::move(source)), stem_(std::move(stem)), units_(std::move(units)) {}

  ConvertedDeck write() {
    if (!m_.end_time) throw InputError({source_, 0, 0}, "*CONTROL_TERMINATION", "is missing: hvi needs an end time");
    if (m_.parts.empty()) throw InputError({source_, 0, 0}, "*PART", "the file defines no part");
    name_bodies();
    std::ostringstream deck;
    deck << "# Converted by `hvi convert` from " << source_ << " (units " << units_
         << ", written in SI). Each *PART is a [[body]]; its geometry is in the file its shape names.\n"
         << "# Pairs of parts without a *CONTACT keyword do not interact (kind = \"none\"; two SPH parts: \"kernel\"),\n"
         << "# as in LS-DYNA. docs/convert.md lists what each keyword becomes.\n";
    for (const std::string& w : m_.warnings) deck << "# " << w << "\n";
    if (!m_.title.empty()) deck << "title = " << toml_string(m_.title) << "\n";
    deck << "\n[run]\nend_time = " << toml_number(*m_.end_time) << "  # *CONTROL_TERMINATION ENDTIM\n";
    if (m_.cfl) deck << "cfl = " << toml_number(*m_.cfl) << "  # *CONTROL_TIMESTEP TSSFAC\n";
    if (m_.output_interval)
      deck << "\n[output]\ninterval = " << toml_number(*m_.output_interval) << "  # *DATABASE_BINARY_D3PLOT DT\n";
    sph_settings(deck);
    materials(deck);
    bodies(deck);
    initial_velocities(deck);
    boundaries(deck);
    walls(deck);
    contacts(deck);
    detonations(deck);
    out_.toml = deck.str();
    out_.warnings = m_.warnings;
    return std::move(out_);
  }

 private:
  const Section& section_of(const Part& p) const { return m_.sections.at(p.section); }

  void name_bodies() {
    std::set<std::string> used;
    for (const auto& [id, part] : m_.parts) {
      std::string name;
      for (const char c : part.title) {
        if (std::isalnum(static_cast<unsigned char>(c))) name += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        else if (!name.empty() && name.back() != '_') name += '_';
      }
      while (!name.empty() && name.back() == '_') name.pop_back();
      if (name.empty() || used.count(name) || !std::isalpha(static_cast<unsigned char>(name[0])))
        name = "part" + std::to_string(id);
      used.insert(name);
      BodyInfo info;
      info.name = name;
      info.sph = section_of(part).sph;
      bodies_[id] = info;
    }
  }

  void sph_settings(std::ostringstream& deck) {
    std::optional<double> cslh;
    for (const auto& [id, part] : m_.parts) {
      const Section& s = section_of(part);
      if (!s.sph) continue;
      if (cslh && *cslh != s.cslh)
        throw InputError(s.where, "*SECTION_SPH CSLH",
                         "hvi has one smoothing-length factor for all SPH bodies ([sph] h_factor): give every "
                         "SPH section the same CSLH");
      cslh = s.cslh;
    }
    if (cslh) deck << "\n[sph]\nh_factor = " << toml_number(*cslh) << "  # *SECTION_SPH CSLH\n";
  }

  void materials(std::ostringstream& deck) {
    std::map<std::int64_t, std::set<std::int64_t>> eos_of;
    for (const auto& [id, part] : m_.parts) eos_of[part.material].insert(part.eos);
    for (const auto& [id, part] : m_.parts) {
      const auto key = std::make_pair(part.material, part.eos);
      if (material_names_.count(key)) continue;
      const auto mat = m_.materials.find(part.material);
      if (mat == m_.materials.end())
        throw InputError(part.where, "*PART MID", "material " + std::to_string(part.material) + " is not defined");
      const Keyword* eos = nullptr;
      if (part.eos != 0) {
        const auto e = m_.eos.find(part.eos);
        if (e == m_.eos.end())
          throw InputError(part.where, "*PART EOSID", "equation of state " + std::to_string(part.eos) + " is not defined");
        eos = &e->second;
      }
      std::string name = "mat" + std::to_string(part.material);
      if (eos_of[part.material].size() > 1) name += "_eos" + std::to_string(part.eos);
      const MaterialEntry entry = material_entry(name, mat->second, eos, m_.units);
      material_names_[key] = name;
      density_[key] = entry.density;
      deck << "\n" << entry.toml;
    }
  }

  void bodies(std::ostringstream& deck) {
    std::map<std::int64_t, std::vector<const Solid*>> solids;
    for (const Solid& s : m_.solids) solids[s.part].push_back(&s);
    std::map<std::int64_t, std::vector<const SphParticle*>> particles;
    for (const SphParticle& p : m_.particles) particles[p.part].push_back(&p);
    for (const auto& [id, part] : m_.parts) {
      BodyInfo& info = bodies_[id];
      const Section& s = section_of(part);
      const std::string material = material_names_.at({part.material, part.eos});
      deck << "\n[[body]]\n# *PART " << id << " " << where_text(part.where) << "\nname = " << toml_string(info.name)
           << "\nmaterial = " << toml_string(material) << "\n";
      if (s.sph) {
        if (solids.count(id)) throw InputError(part.where, "*PART SECID", "an SPH section, but the part has solid elements");
        if (!particles.count(id)) throw InputError(part.where, "*PART PID", "the part has no *ELEMENT_SPH particles");
        sph_body(deck, part, s, particles[id], density_.at({part.material, part.eos}), info);
      } else {
        if (particles.count(id)) throw InputError(part.where, "*PART SECID", "a solid section, but the part has SPH particles");
        if (!solids.count(id)) throw InputError(part.where, "*PART PID", "the part has no *ELEMENT_SOLID elements");
        fem_body(deck, part, s, solids[id], info);
      }
    }
  }

  const Vec3& node(std::int64_t id, const SourceLocation& used_at, const std::string& what) const {
    const auto n = m_.nodes.find(id);
    if (n == m_.nodes.end())
      throw InputError(used_at, what, "refers to node " + std::to_string(id) + ", which is not defined");
    return n->second;
  }

  void fem_body(std::ostringstream& deck, const Part& part, const Section& s, const std::vector<const Solid*>& solids,
                BodyInfo& info) {
    std::set<std::int64_t> used;
    double edges = 0.0;
    static const int kEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                      {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    for (const Solid* e : solids) {
      for (const std::int64_t n : e->nodes) used.insert(n);
      for (const auto& edge : kEdges) {
        const Vec3& a = node(e->nodes[edge[0]], part.where, "*ELEMENT_SOLID");
        const Vec3& b = node(e->nodes[edge[1]], part.where, "*ELEMENT_SOLID");
        edges += std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
      }
    }
    info.spacing = derived(edges / (12.0 * solids.size()));
    info.nodes.assign(used.begin(), used.end());
    std::ostringstream mesh;
    mesh << "$ part " << part.id << " of " << source_ << ", converted by hvi convert (SI units)\n*KEYWORD\n*NODE\n";
    for (const std::int64_t n : used) {
      const Vec3& x = m_.nodes.at(n);
      mesh << n << "," << toml_number(x[0]) << "," << toml_number(x[1]) << "," << toml_number(x[2]) << "\n";
    }
    mesh << "*ELEMENT_SOLID\n";
    for (const Solid* e : solids) {
      mesh << e->id << "," << e->part;
      for (const std::int64_t n : e->nodes) mesh << "," << n;
      mesh << "\n";
    }
    mesh << "*END\n";
    const std::string file = stem_ + "_" + info.name + ".k";
    out_.files.push_back({file, mesh.str()});
    deck << "method = \"fem\"\nspacing = " << toml_number(info.spacing) << "  # the mean element edge\n"
         << "element = " << (s.element_form == 2 ? "\"bbar\"" : "\"one_point\"") << "  # *SECTION_SOLID ELFORM "
         << s.element_form << "\n";
    hourglass(deck, part);
    deck << "shape = { kind = \"mesh_file\", file = " << toml_string(file) << ", format = \"lsdyna\" }\n";
  }

  // *HOURGLASS: HGID IHQ QM; IHQ 1-3 viscous, 4-5 stiffness (Flanagan-Belytschko), QM the coefficient.
  void hourglass(std::ostringstream& deck, const Part& part) {
    if (part.hourglass == 0) return;
    const auto hg = m_.hourglass.find(part.hourglass);
    if (hg == m_.hourglass.end())
      throw InputError(part.where, "*PART HGID", "hourglass control " + std::to_string(part.hourglass) + " is not defined");
    const CardFields f(hg->second, 0, {{"HGID"}, {"IHQ"}, {"QM"}}, m_.units);
    const std::int64_t ihq = f.integer("IHQ", 1);
    if (ihq < 1 || ihq > 5) f.fail("IHQ", "is not supported: 1-3 (viscous) or 4-5 (stiffness)");
    deck << "hourglass = { kind = " << (ihq <= 3 ? "\"viscous\"" : "\"stiffness\"")
         << ", coefficient = " << toml_number(f.number("QM", 0.1)) << " }  # *HOURGLASS " << part.hourglass << "\n";
  }

  void sph_body(std::ostringstream& deck, const Part& part, const Section& s,
                const std::vector<const SphParticle*>& particles, double density, BodyInfo& info) {
    std::ostringstream csv;
    csv << "x,y,z,volume\n";
    std::vector<double> volumes;
    for (const SphParticle* p : particles) {
      const Vec3& x = node(p->node, part.where, "*ELEMENT_SPH");
      const double volume = p->mass / density;
      volumes.push_back(volume);
      info.nodes.push_back(p->node);
      csv << toml_number(x[0]) << "," << toml_number(x[1]) << "," << toml_number(x[2]) << "," << toml_number(volume)
          << "\n";
    }
    std::nth_element(volumes.begin(), volumes.begin() + volumes.size() / 2, volumes.end());
    info.spacing = derived(s.initial_h > 0 ? s.initial_h / s.cslh : std::cbrt(volumes[volumes.size() / 2]));
    const std::string file = stem_ + "_" + info.name + ".csv";
    out_.files.push_back({file, csv.str()});
    deck << "spacing = " << toml_number(info.spacing)
         << (s.initial_h > 0 ? "  # *SECTION_SPH SPHINI / CSLH\n" : "  # the cube root of the median particle volume\n")
         << "shape = { kind = \"particle_file\", file = " << toml_string(file) << " }\n";
  }

  // The parts a set or id of type `type` names: 2 part set, 3 part (LS-DYNA's STYP/MSTYP).
  std::vector<std::int64_t> parts_of(const CardFields& f, const std::string& id_field, std::int64_t type,
                                     const std::string& type_field) const {
    const std::int64_t id = f.integer(id_field, 0);
    if (type == 3) {
      if (!m_.parts.count(id)) f.fail(id_field, "part " + std::to_string(id) + " is not defined");
      return {id};
    }
    if (type == 2) {
      const auto set = m_.part_sets.find(id);
      if (set == m_.part_sets.end()) f.fail(id_field, "part set " + std::to_string(id) + " is not defined");
      for (const std::int64_t p : set->second)
        if (!m_.parts.count(p)) f.fail(id_field, "part set " + std::to_string(id) + " names part " + std::to_string(p) + ", which is not defined");
      return set->second;
    }
    f.fail(type_field, "is not supported: hvi's contacts are between parts (2: a part set, 3: a part)");
  }

  // *INITIAL_VELOCITY_GENERATION: ID STYP OMEGA VX VY VZ IVATN ICID / XC YC ZC NX NY NZ PHASE IRIGID.
  void initial_velocities(std::ostringstream& deck) {
    for (const Keyword& k : m_.initial_velocities) {
      const CardFields f(k, 0, {{"ID"}, {"STYP"}, {"OMEGA", Dim::Rate}, {"VX", Dim::Velocity}, {"VY", Dim::Velocity},
                                {"VZ", Dim::Velocity}, {"IVATN"}, {"ICID"}}, m_.units);
      const CardFields g(k, 1, {{"XC", Dim::Length}, {"YC", Dim::Length}, {"ZC", Dim::Length}, {"NX"}, {"NY"}, {"NZ"},
                                {"PHASE"}, {"IRIGID"}}, m_.units);
      if (f.integer("IVATN", 0) != 0) f.fail("IVATN", "is not supported (slave parts of rigid bodies)");
      if (f.integer("ICID", 0) != 0) f.fail("ICID", "is not supported: give the velocity in the global frame");
      if (g.integer("IRIGID", 0) != 0) g.fail("IRIGID", "is not supported (hvi has no rigid bodies)");
      const std::int64_t styp = f.integer("STYP", 2);
      if (styp != 1 && styp != 2) f.fail("STYP", "is not supported: 1 (a part set) or 2 (a part)");
      const std::vector<std::int64_t> parts = parts_of(f, "ID", styp == 1 ? 2 : 3, "STYP");
      const double omega = f.number("OMEGA");
      Vec3 axis{g.number("NX"), g.number("NY"), g.number("NZ")};
      const double norm = std::hypot(axis[0], axis[1], axis[2]);
      if (omega != 0 && !(norm > 0)) g.fail("NX", "a spin (OMEGA) needs its axis NX, NY, NZ");
      for (const std::int64_t p : parts) {
        deck << "\n[[initial]]\n# " << k.name << " " << where_text(k.where) << "\nbody = " << toml_string(bodies_.at(p).name)
             << "\nvelocity = " << vec({f.number("VX"), f.number("VY"), f.number("VZ")}) << "\n";
        if (omega != 0) {
          deck << "angular_velocity = " << vec({omega * axis[0] / norm, omega * axis[1] / norm, omega * axis[2] / norm})
               << "\ncenter = " << vec({g.number("XC"), g.number("YC"), g.number("ZC")}) << "\n";
        }
      }
    }
  }

  // *BOUNDARY_SPC_SET: NSID CID DOFX DOFY DOFZ DOFRX DOFRY DOFRZ. hvi fixes the nodes of a body
  // inside a region: a node set becomes the box around its nodes in each part, and it must hold no
  // other node of that part.
  void boundaries(std::ostringstream& deck) {
    for (const Keyword& k : m_.spcs) {
      for (std::size_t c = 0; c < k.cards.size(); ++c) {
        const CardFields f(k, c, {{"NSID"}, {"CID"}, {"DOFX"}, {"DOFY"}, {"DOFZ"}, {"DOFRX"}, {"DOFRY"}, {"DOFRZ"}},
                           m_.units);
        if (f.integer("CID", 0) != 0) f.fail("CID", "is not supported: constraints in the global frame only");
        std::string fix;
        for (const char* dof : {"DOFX", "DOFY", "DOFZ"}) {
          const std::int64_t v = f.integer(dof, 0);
          if (v != 0 && v != 1) f.fail(dof, "must be 0 or 1");
          if (v == 1) fix += std::string(fix.empty() ? "" : ", ") + "\"" + static_cast<char>(std::tolower(dof[3])) + "\"";
        }
        if (fix.empty()) continue;  // rotations only: solids and particles have none
        for (const auto& [part, box] : node_set_boxes(f, "NSID"))
          deck << "\n[[boundary]]\n# " << k.name << " " << where_text(f.where()) << " (node set "
               << f.integer("NSID", 0) << ")\nbody = " << toml_string(bodies_.at(part).name)
               << "\nregion = { kind = \"box\", min = " << vec(box.first) << ", max = " << vec(box.second)
               << " }\nfix = [" << fix << "]\n";
      }
    }
  }

  std::vector<std::pair<std::int64_t, std::pair<Vec3, Vec3>>> node_set_boxes(const CardFields& f,
                                                                               const std::string& field) const {
    const std::int64_t id = f.integer(field, 0);
    const auto set = m_.node_sets.find(id);
    if (set == m_.node_sets.end()) f.fail(field, "node set " + std::to_string(id) + " is not defined");
    const std::set<std::int64_t> members(set->second.begin(), set->second.end());
    std::vector<std::pair<std::int64_t, std::pair<Vec3, Vec3>>> out;
    std::size_t found = 0;
    for (const auto& [part, info] : bodies_) {
      Vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
      std::size_t count = 0;
      for (const std::int64_t n : info.nodes) {
        if (!members.count(n)) continue;
        ++count;
        const Vec3& x = m_.nodes.at(n);
        for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], x[d]), hi[d] = std::max(hi[d], x[d]);
      }
      if (count == 0) continue;
      found += count;
      const double margin = 0.01 * info.spacing;
      for (int d = 0; d < 3; ++d) lo[d] -= margin, hi[d] += margin;
      for (const std::int64_t n : info.nodes) {
        const Vec3& x = m_.nodes.at(n);
        const bool inside = x[0] >= lo[0] && x[0] <= hi[0] && x[1] >= lo[1] && x[1] <= hi[1] && x[2] >= lo[2] && x[2] <= hi[2];
        if (inside && !members.count(n))
          f.fail(field, "node set " + std::to_string(id) + " is not the nodes of a box in part " +
                            std::to_string(part) + ": node " + std::to_string(n) +
                            " lies inside its nodes' bounding box but not in the set (hvi's [[boundary]] takes a region)");
      }
      out.push_back({part, {lo, hi}});
    }
    if (found < members.size())
      f.fail(field, "node set " + std::to_string(id) + " names nodes that belong to no part's elements or particles");
    return out;
  }

  // *RIGIDWALL_PLANAR: NSID NSIDEX BOXID OFFSET BIRTH DEATH RWKSF / XT YT ZT XH YH ZH FRIC WVEL.
  void walls(std::ostringstream& deck) {
    for (const Keyword& k : m_.walls) {
      const CardFields f(k, 0, {{"NSID"}, {"NSIDEX"}, {"BOXID"}, {"OFFSET", Dim::Length}, {"BIRTH", Dim::Time},
                                {"DEATH", Dim::Time}, {"RWKSF"}}, m_.units);
      const CardFields g(k, 1, {{"XT", Dim::Length}, {"YT", Dim::Length}, {"ZT", Dim::Length}, {"XH", Dim::Length},
                                {"YH", Dim::Length}, {"ZH", Dim::Length}, {"FRIC"}, {"WVEL", Dim::Velocity}}, m_.units);
      for (const char* field : {"NSID", "NSIDEX", "BOXID"})
        if (f.integer(field, 0) != 0) f.fail(field, "is not supported: hvi's walls act on every node and particle");
      if (f.number("OFFSET") != 0) f.fail("OFFSET", "is not supported");
      if (f.number("BIRTH") != 0) f.fail("BIRTH", "is not supported: hvi's walls act from t = 0");
      if (f.given("DEATH") && f.number("DEATH") < 1e20 * si_factor(Dim::Time, m_.units) && f.number("DEATH") != 0)
        f.fail("DEATH", "is not supported: hvi's walls act to the end");
      if (g.number("WVEL") != 0) g.fail("WVEL", "is not supported");
      const Vec3 tail{g.number("XT"), g.number("YT"), g.number("ZT")};
      const Vec3 normal{g.number("XH") - tail[0], g.number("YH") - tail[1], g.number("ZH") - tail[2]};
      if (!(std::hypot(normal[0], normal[1], normal[2]) > 0))
        g.fail("XH", "the head (XH, YH, ZH) must differ from the tail (XT, YT, ZT): it gives the normal");
      deck << "\n[[wall]]\n# " << k.name << " " << where_text(k.where) << "\npoint = " << vec(tail)
           << "\nnormal = " << vec(normal) << "\nfriction = " << toml_number(g.number("FRIC")) << "\n";
    }
  }

  void pair(std::ostringstream& deck, std::int64_t a, std::int64_t b, const std::string& settings, const Keyword& k) {
    const auto key = std::minmax(a, b);
    if (!paired_.insert(key).second)
      throw InputError(k.where, k.name, "parts " + std::to_string(a) + " and " + std::to_string(b) +
                                            " are already in a contact: hvi takes one per pair");
    deck << "\n[[contact]]\n# " << k.name << " " << where_text(k.where) << "\nbodies = [" << toml_string(bodies_.at(a).name);
    if (a != b) deck << ", " << toml_string(bodies_.at(b).name);
    deck << "]\n" << settings;
  }

  // *CONTACT_..._SURFACE_TO_SURFACE / NODES_TO_SURFACE: SSID MSID SSTYP MSTYP SBOXID MBOXID SPR MPR /
  // FS FD DC VC VDC PENCHK BT DT / SFS SFM SST MST SFST SFMT FSF VSF. hvi's penalty contact is
  // symmetric (both surfaces' nodes) with the segment-based stiffness (LS-DYNA's SOFT = 2).
  void contacts(std::ostringstream& deck) {
    for (const Keyword& k : m_.ties) tie(deck, k);
    for (const Keyword& k : m_.contacts) {
      const CardFields a(k, 0, {{"SSID"}, {"MSID"}, {"SSTYP"}, {"MSTYP"}, {"SBOXID"}, {"MBOXID"}, {"SPR"}, {"MPR"}},
                         m_.units);
      const CardFields b(k, 1, {{"FS"}, {"FD"}, {"DC"}, {"VC", Dim::Stress}, {"VDC"}, {"PENCHK"}, {"BT", Dim::Time},
                                {"DT", Dim::Time}}, m_.units);
      const CardFields c(k, 2, {{"SFS"}, {"SFM"}, {"SST"}, {"MST"}, {"SFST"}, {"SFMT"}, {"FSF"}, {"VSF"}}, m_.units);
      for (const char* field : {"SBOXID", "MBOXID"})
        if (a.integer(field, 0) != 0) a.fail(field, "is not supported: contacts between whole parts");
      const double fs = b.number("FS"), fd = b.number("FD", fs);
      if (fs < 0) b.fail("FS", "must not be negative");
      if (fd != fs && b.given("FD") && fd != 0) b.fail("FD", "hvi's friction has one coefficient: give FD = FS");
      if (b.number("DC") != 0) b.fail("DC", "is not supported: one friction coefficient");
      if (b.number("VC") != 0) b.fail("VC", "is not supported");
      if (b.number("BT") != 0) b.fail("BT", "is not supported: contacts act from t = 0");
      if (b.given("DT") && b.number("DT") != 0 && b.number("DT") < 1e20 * si_factor(Dim::Time, m_.units))
        b.fail("DT", "is not supported: contacts act to the end");
      const double vdc = b.number("VDC");
      if (vdc < 0 || vdc > 100) b.fail("VDC", "must lie in [0, 100] (% of critical damping)");
      const double scale = c.number("SFS", 1.0) * c.number("SFM", 1.0);
      if (!(scale > 0 && scale <= 4)) c.fail("SFS", "SFS x SFM must lie in (0, 4], hvi's penalty_scale");
      for (const char* field : {"SST", "MST", "FSF", "VSF"})
        if (c.given(field) && c.number(field) != 0 && c.number(field) != 1) c.fail(field, "is not supported");
      std::ostringstream settings;
      settings << "kind = \"penalty\"\npenalty_scale = " << toml_number(scale) << "  # SFS x SFM\n"
               << "damping = " << toml_number(vdc / 100) << "  # VDC / 100\nfriction = " << toml_number(fs) << "\n";
      const auto slaves = parts_of(a, "SSID", a.integer("SSTYP", 0), "SSTYP");
      const auto masters = parts_of(a, "MSID", a.integer("MSTYP", 0), "MSTYP");
      for (const std::int64_t s : slaves)
        for (const std::int64_t m : masters) {
          if (s == m && bodies_.at(s).sph) a.fail("SSID", "an SPH part's contact with itself is its SPH sums");
          pair(deck, s, m, settings.str(), k);
        }
    }
    // LS-DYNA's parts meet only through a contact (SPH parts through their kernel sums).
    for (auto a = bodies_.begin(); a != bodies_.end(); ++a)
      for (auto b = std::next(a); b != bodies_.end(); ++b) {
        if (paired_.count(std::minmax(a->first, b->first))) continue;
        deck << "\n[[contact]]\nbodies = [" << toml_string(a->second.name) << ", " << toml_string(b->second.name) << "]\nkind = "
             << (a->second.sph && b->second.sph ? "\"kernel\"" : "\"none\"") << "  # no *CONTACT between them\n";
      }
  }

  // *CONTACT_TIED_NODES_TO_SURFACE_OFFSET: SSID MSID SSTYP MSTYP; the slave side an SPH part (or
  // part set), the master an FE part: hvi's tied contact with offset (thesis 4.3).
  void tie(std::ostringstream& deck, const Keyword& k) {
    const CardFields a(k, 0, {{"SSID"}, {"MSID"}, {"SSTYP"}, {"MSTYP"}}, m_.units);
    const auto slaves = parts_of(a, "SSID", a.integer("SSTYP", 0), "SSTYP");
    const auto masters = parts_of(a, "MSID", a.integer("MSTYP", 0), "MSTYP");
    for (const std::int64_t s : slaves)
      for (const std::int64_t m : masters) {
        if (!bodies_.at(s).sph || bodies_.at(m).sph)
          a.fail("SSID", "hvi ties SPH particles (the slave side) to an FE surface (the master side)");
        pair(deck, s, m, "kind = \"tied\"\n", k);
      }
  }

  // *INITIAL_DETONATION: PID X Y Z LT (PID 0: every explosive part).
  void detonations(std::ostringstream& deck) {
    for (const Keyword& k : m_.detonations) {
      for (std::size_t c = 0; c < k.cards.size(); ++c) {
        const CardFields f(k, c, {{"PID"}, {"X", Dim::Length}, {"Y", Dim::Length}, {"Z", Dim::Length}, {"LT", Dim::Time}},
                           m_.units);
        const std::int64_t pid = f.integer("PID", 0);
        if (pid < 0) f.fail("PID", "is not supported: a negative PID (an acoustic boundary)");
        std::vector<std::int64_t> parts;
        if (pid != 0) {
          if (!m_.parts.count(pid)) f.fail("PID", "part " + std::to_string(pid) + " is not defined");
          parts.push_back(pid);
        } else {
          for (const auto& [id, part] : m_.parts) {
            const Keyword& mat = m_.materials.at(part.material);
            if (mat.name == "*MAT_HIGH_EXPLOSIVE_BURN" || mat.name == "*MAT_008") parts.push_back(id);
          }
          if (parts.empty()) f.fail("PID", "no part is made of *MAT_HIGH_EXPLOSIVE_BURN");
        }
        for (const std::int64_t p : parts)
          deck << "\n[[detonation]]\n# " << k.name << " " << where_text(f.where()) << "\nbody = "
               << toml_string(bodies_.at(p).name) << "\npoint = " << vec({f.number("X"), f.number("Y"), f.number("Z")})
               << "\ntime = " << toml_number(f.number("LT")) << "\n";
      }
    }
  }

  const KeywordModel& m_;
  std::string source_, stem_, units_;
  std::map<std::int64_t, BodyInfo> bodies_;
  std::map<std::pair<std::int64_t, std::int64_t>, std::string> material_names_;
  std::map<std::pair<std::int64_t, std::int64_t>, double> density_;
  std::set<std::pair<std::int64_t, std::int64_t>> paired_;
  ConvertedDeck out_;
};

}  // namespace

ConvertedDeck convert_keywords(const std::vector<Keyword>& keywords, const std::string& source,
                               const std::string& stem, const std::string& units) {
  const KeywordModel model = gather_keywords(keywords, units_named(units));
  return DeckWriter(model, source, stem, units).write();
}

}  // namespace hvi::convert
