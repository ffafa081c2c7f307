// Contact modes: the face lattice of each piece of the admissible displacement set, merged
// into contact-level modes (see modes.hpp for the definitions and the merge).
#include "polycone/analysis/modes.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <utility>

#include "choice_walk.hpp"
#include "mode_region.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/linalg/elimination.hpp"

namespace polycone {
namespace {

constexpr const char* kWhat = "the contact modes";

// Which contact and which of its normals a constraint row comes from.
struct RowLabel {
  std::size_t contact = 0;
  std::size_t normal = 0;
};

// The scene as the tree of choice_walk.hpp, with each row's label.
struct Tree {
  std::size_t dof = 0;
  Matrix common;
  std::vector<RowLabel> common_labels;
  std::vector<std::vector<Matrix>> levels;  // one per "any" contact with several normals
  std::vector<std::size_t> level_contact;
  std::vector<bool> any;  // per contact: "any" with several normals
};

Tree build_tree(const Scene& scene) {
  validate(scene);
  Tree t;
  t.dof = dof(scene.space);
  for (std::size_t i = 0; i < scene.contacts.size(); ++i) {
    const Contact& c = scene.contacts[i];
    const bool any = c.combine == Combine::any && c.normals.size() > 1;
    t.any.push_back(any);
    if (any) {
      std::vector<Matrix> alternatives;
      for (const auto& n : c.normals)
        alternatives.push_back({contact_vector(scene.space, c.point, n)});
      t.levels.push_back(std::move(alternatives));
      t.level_contact.push_back(i);
      continue;
    }
    for (std::size_t k = 0; k < c.normals.size(); ++k) {
      t.common.push_back(contact_vector(scene.space, c.point, c.normals[k]));
      t.common_labels.push_back({i, k});
    }
  }
  return t;
}

// A mode's identity: its contacting contacts and their tight normals ("all" contacts), then
// the slidings as (contact, normal, signs).
using Sliding = std::tuple<std::size_t, std::size_t, std::vector<int>>;
using ModeKey = std::tuple<std::vector<std::size_t>, std::vector<std::vector<std::size_t>>,
                           std::vector<Sliding>>;

// Where a contacting mode is realized: a face of one piece, as a region, with a witness and
// the normal each contacting contact's tangent comes from.
struct Realization {
  ContactMode mode;
  detail::ModeRegion region;
  std::vector<std::size_t> tangent_normal;  // parallel to mode.contacting
};

using Bits = std::vector<char>;

// The faces of face{rows} = span{rays} + lin{lines}, each as its set of rays, from the
// lineality space up: a face's children are the closures of it plus one more ray.
std::vector<Bits> faces_of(const Matrix& rows, const SpanForm& span, std::size_t max_faces) {
  const std::size_t m = rows.size(), k = span.rays.size();
  std::vector<Bits> zero(k, Bits(m, 0));  // zero[r][i]: row i vanishes on ray r
  for (std::size_t r = 0; r < k; ++r)
    for (std::size_t i = 0; i < m; ++i) zero[r][i] = sgn(dot(rows[i], span.rays[r])) == 0;
  auto close = [&](const Bits& rays) {
    Bits tight(m, 1);
    for (std::size_t r = 0; r < k; ++r)
      if (rays[r])
        for (std::size_t i = 0; i < m; ++i) tight[i] = tight[i] && zero[r][i];
    Bits closed(k, 0);
    for (std::size_t r = 0; r < k; ++r) {
      bool all = true;
      for (std::size_t i = 0; i < m && all; ++i) all = !tight[i] || zero[r][i];
      closed[r] = all;
    }
    return closed;
  };
  std::vector<Bits> faces = {close(Bits(k, 0))};
  std::set<Bits> seen(faces.begin(), faces.end());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    check_time_limit(kWhat);
    for (std::size_t r = 0; r < k; ++r) {
      if (faces[f][r]) continue;
      Bits grown = faces[f];
      grown[r] = 1;
      Bits closed = close(grown);
      if (!seen.insert(closed).second) continue;
      faces.push_back(std::move(closed));
      if (faces.size() > max_faces)
        throw LimitError(std::string(kWhat) +
                         ": a piece of the admissible displacement set has "
                         "more than " +
                         std::to_string(max_faces) + " faces; raise the limit (" +
                         option_key("max_modes") + ") to go on");
    }
  }
  return faces;
}

// The realizations of one piece's faces as contact-level modes (see modes.hpp: an "any"
// contact's face counts where its other normals' rows are >= 0).
void piece_modes(const Scene& scene, const Tree& t, const std::vector<std::size_t>& choice,
                 const Matrix& rows, const SpanForm& span, std::size_t max_faces,
                 std::vector<Realization>& out, std::size_t& faces_seen) {
  std::vector<RowLabel> labels = t.common_labels;
  for (std::size_t l = 0; l < t.levels.size(); ++l)
    labels.push_back({t.level_contact[l], choice[l]});
  const std::vector<Bits> faces = faces_of(rows, span, max_faces);
  faces_seen += faces.size();
  for (const Bits& face : faces) {
    check_time_limit(kWhat);
    Vector witness(t.dof, 0);
    for (std::size_t r = 0; r < face.size(); ++r)
      if (face[r])
        for (std::size_t j = 0; j < t.dof; ++j) witness[j] += span.rays[r][j];
    make_primitive(witness);
    Realization real;
    real.region.dof = t.dof;
    std::map<std::size_t, std::vector<std::size_t>> tight;  // contact -> its tight normals
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (sgn(dot(rows[i], witness)) == 0) {
        real.region.zero.push_back(rows[i]);
        tight[labels[i].contact].push_back(labels[i].normal);
      } else {
        real.region.negative.push_back(rows[i]);
      }
    }
    for (const auto& [contact, normals] : tight) {
      const Contact& c = scene.contacts[contact];
      real.mode.contacting.push_back(contact);
      const bool all_several = !t.any[contact] && c.normals.size() > 1;
      real.mode.tight_normals.push_back(all_several ? normals : std::vector<std::size_t>{});
      real.tangent_normal.push_back(normals.front());
      if (!t.any[contact]) continue;
      for (std::size_t k = 0; k < c.normals.size(); ++k)
        if (k != normals.front())
          real.region.nonnegative.push_back(contact_vector(scene.space, c.point, c.normals[k]));
    }
    if (!real.region.nonnegative.empty()) {
      bool holds = true;
      for (const Vector& g : real.region.nonnegative) holds = holds && sgn(dot(g, witness)) >= 0;
      if (!holds) {
        auto point = detail::strict_point(real.region, {}, {});
        if (!point) continue;
        witness = std::move(*point);
      }
    }
    real.mode.twist = std::move(witness);
    out.push_back(std::move(real));
  }
}

// The mode where every contact stays in contact at every normal: dq = 0. It is a face of
// every nonzero piece (the lineality space); this one stands in when every piece is {0}.
Realization all_contacting(const Scene& scene, std::size_t dof) {
  Realization real;
  real.region.dof = dof;
  real.mode.twist = Vector(dof, 0);
  for (std::size_t i = 0; i < scene.contacts.size(); ++i) {
    const Contact& c = scene.contacts[i];
    real.mode.contacting.push_back(i);
    std::vector<std::size_t> normals;
    for (std::size_t k = 0; k < c.normals.size(); ++k) {
      real.region.zero.push_back(contact_vector(scene.space, c.point, c.normals[k]));
      normals.push_back(k);
    }
    const bool all_several = c.combine == Combine::all && c.normals.size() > 1;
    real.mode.tight_normals.push_back(all_several ? normals : std::vector<std::size_t>{});
    real.tangent_normal.push_back(0);
  }
  return real;
}

// Sticking first, then sliding +, then -; for sorting.
int sign_rank(int s) { return s == 0 ? 0 : s > 0 ? 1 : 2; }

ModeKey key_of(const ContactMode& m) {
  std::vector<Sliding> slidings;
  for (const ContactSliding& s : m.sliding) {
    std::vector<int> ranks;
    for (int x : s.signs) ranks.push_back(sign_rank(x));
    slidings.emplace_back(s.contact, s.normal, std::move(ranks));
  }
  return {m.contacting, m.tight_normals, std::move(slidings)};
}

// The same cell is found in the pieces of each normal of an "any" contact that vanishes on
// the whole cell (planar: opposite or parallel normals; spatial: also the point sliding
// along the edge of two faces), each time with that normal's tangents. So that it is one
// mode, a sliding contact names the first such normal, and its signs are read from that
// normal's tangents at the witness: they are constant on the cell, since the point's
// velocity, orthogonal to every such normal, has a fixed direction on it.
void canonical_tangent(const Scene& scene, const Matrix& equalities, std::size_t rank_of_cell,
                       const Vector& witness, ContactSliding& s) {
  const Contact& c = scene.contacts[s.contact];
  if (c.combine != Combine::any) return;
  for (std::size_t j = 0; j < s.normal; ++j) {
    Matrix grown = equalities;
    grown.push_back(contact_vector(scene.space, c.point, c.normals[j]));
    if (rank(std::move(grown), witness.size()) != rank_of_cell) continue;
    s.normal = j;
    s.signs.clear();
    for (const Vector& t : tangential_rows(scene.space, c, j))
      s.signs.push_back(sgn(dot(t, witness)));
    return;
  }
}

// Splits a realization into its sticking/sliding cells.
std::vector<ContactMode> cells_of(const Scene& scene, const Realization& real,
                                  std::size_t max_cells) {
  Matrix rows;
  std::vector<std::size_t> first_row;
  for (std::size_t a = 0; a < real.mode.contacting.size(); ++a) {
    first_row.push_back(rows.size());
    const Matrix t = tangential_rows(scene.space, scene.contacts[real.mode.contacting[a]],
                                     real.tangent_normal[a]);
    rows.insert(rows.end(), t.begin(), t.end());
  }
  first_row.push_back(rows.size());
  std::vector<ContactMode> out;
  for (detail::SignCell& cell : detail::sign_cells(real.region, real.mode.twist, rows, max_cells)) {
    ContactMode m = real.mode;
    m.twist = std::move(cell.witness);
    // the cell's equalities (its region's, and the tangential rows it is zero on) and their
    // rank, for canonical_tangent: only where an "any" contact with several normals slides
    Matrix equalities;
    std::size_t rank_of_cell = 0;
    const bool any_several =
        std::any_of(m.contacting.begin(), m.contacting.end(), [&](std::size_t i) {
          const Contact& c = scene.contacts[i];
          return c.combine == Combine::any && c.normals.size() > 1;
        });
    if (any_several) {
      equalities = real.region.zero;
      for (std::size_t j = 0; j < rows.size(); ++j)
        if (cell.signs[j] == 0) equalities.push_back(rows[j]);
      rank_of_cell = rank(equalities, real.region.dof);
    }
    for (std::size_t a = 0; a < m.contacting.size(); ++a) {
      ContactSliding s;
      s.contact = m.contacting[a];
      s.signs.assign(cell.signs.begin() + static_cast<std::ptrdiff_t>(first_row[a]),
                     cell.signs.begin() + static_cast<std::ptrdiff_t>(first_row[a + 1]));
      // a sticking contact's point does not move: no normal to name
      s.normal = s.sticking() ? 0 : real.tangent_normal[a];
      if (!s.sticking()) canonical_tangent(scene, equalities, rank_of_cell, m.twist, s);
      m.sliding.push_back(std::move(s));
    }
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace

ContactModes contact_modes(const Scene& scene, const ModesOptions& options) {
  const Tree t = build_tree(scene);
  ContactModes out;
  out.dof = t.dof;
  out.friction = options.friction;
  std::vector<Realization> reals;
  // progress (budget.hpp): the pieces walked, then the realizations merged
  const ProgressStage progress("contact modes");
  detail::walk_choices(
      t, options.analysis, /*certify=*/false, kWhat,
      [&](const std::vector<std::size_t>& choice, const Cone& piece, const Matrix& rows,
          const NonzeroResult&) {
        progress.set_done(++out.pieces);
        piece_modes(scene, t, choice, rows, piece.span(), options.max_modes, reals, out.faces);
        return true;
      },
      [](const std::vector<std::size_t>&, NonzeroResult&&) {});
  if (out.pieces == 0) reals.push_back(all_contacting(scene, t.dof));

  auto too_many = [&] {
    return LimitError(std::string(kWhat) + ": more than " + std::to_string(options.max_modes) +
                      " modes; raise the limit (" + option_key("max_modes") + ") to go on");
  };
  // merge: the first realization of each contact-level mode gives its witness
  std::map<ModeKey, std::size_t> contacting_index;
  std::map<ModeKey, ContactMode> modes;
  progress.set_done(0);
  progress.set_expected(reals.size());
  for (const Realization& real : reals) {
    progress.add();
    const ModeKey key = key_of(real.mode);
    if (contacting_index.emplace(key, contacting_index.size()).second && !options.friction)
      modes.emplace(key, real.mode);
    if (contacting_index.size() > options.max_modes) throw too_many();
    if (!options.friction) continue;
    for (ContactMode& cell : cells_of(scene, real, options.max_modes)) {
      ModeKey cell_key = key_of(cell);
      modes.emplace(std::move(cell_key), std::move(cell));
      if (modes.size() > options.max_modes) throw too_many();
    }
  }
  out.contacting_modes = contacting_index.size();
  std::vector<std::pair<ModeKey, ContactMode>> sorted(modes.begin(), modes.end());
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
    const std::size_t na = std::get<0>(a.first).size(), nb = std::get<0>(b.first).size();
    if (na != nb) return na > nb;
    return a.first < b.first;
  });
  for (auto& [key, mode] : sorted) out.modes.push_back(std::move(mode));
  return out;
}

}  // namespace polycone
