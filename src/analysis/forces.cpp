#include "polycone/analysis/forces.hpp"

#include <set>
#include <string>

#include "polycone/cone/decisions.hpp"
#include "polycone/cone/operations.hpp"
#include "polycone/errors.hpp"
#include "polycone/linalg/elimination.hpp"
#include "polycone/time_limit.hpp"

namespace polycone {

Cone admissible_forces(const DisplacementSet& a) {
  return a.as_union().polar();  // eq. (31): F = (A_1 + ... + A_N)*
}

namespace {

Vector negated(const Vector& v) {
  Vector out(v);
  for (auto& x : out) x = -x;
  return out;
}

Cone negated(const Cone& c) {
  const SpanForm& s = c.span();
  SpanForm out{s.dim, {}, s.lines};
  for (const auto& r : s.rays) out.rays.push_back(negated(r));
  return Cone::from_span(std::move(out));
}

// The rows of a cone's face form (minimal), equalities as two opposite inequalities.
void append_face_rows(const Cone& c, Matrix& rows) {
  const FaceForm& f = c.face();
  rows.insert(rows.end(), f.inequalities.begin(), f.inequalities.end());
  for (const auto& e : f.equalities) {
    rows.push_back(e);
    rows.push_back(negated(e));
  }
}

}  // namespace

HybridControl hybrid_control(const DisplacementSet& a, const Cone& force_set,
                             const AnalysisOptions& options) {
  HybridControl h;
  h.position_both_senses = ConeUnion(a.dof);
  // the intersection of the lineality spaces L_i is the kernel of all their complements
  Matrix complements;
  for (const auto& p : a.pieces) {
    const Matrix perp = nullspace(p.cone.span().lines, a.dof);
    complements.insert(complements.end(), perp.begin(), perp.end());
    h.piece_lineality.push_back(p.cone.span().lines);
  }
  if (!a.pieces.empty()) h.position_bidirectional = nullspace(complements, a.dof);

  // B = union over (i, j) of A_i n (-A_j); the (j, i) term is the negative of the (i, j) one.
  const std::size_t n = a.pieces.size();
  const std::size_t pairs = n * (n + 1) / 2;
  if (n > 0 && pairs > options.max_pieces)
    throw LimitError("hybrid control needs " + std::to_string(pairs) +
                     " intersections of pairs of pieces, more than the limit of " +
                     std::to_string(options.max_pieces) + "; raise it (--max-pieces) to go on");
  std::vector<Matrix> rows(n);
  for (std::size_t i = 0; i < n; ++i) append_face_rows(a.pieces[i].cone, rows[i]);
  ConeUnion both(a.dof);
  for (std::size_t i = 0; i < n; ++i) {
    both.add(Cone::from_span(SpanForm{a.dof, {}, a.pieces[i].cone.span().lines}));
    for (std::size_t j = i + 1; j < n; ++j) {
      check_time_limit("hybrid control");
      FaceForm f{a.dof, rows[i], {}};
      for (const auto& r : rows[j]) f.inequalities.push_back(negated(r));
      Cone c = Cone::from_face(std::move(f));
      const SpanForm& s = c.span();
      if (s.rays.empty() && s.lines.empty()) continue;
      both.add(negated(c));
      both.add(std::move(c));
    }
  }
  h.position_both_senses = both.simplified(options.method);

  // one sense: the rays whose negatives no piece holds
  const ConeUnion whole = a.as_union();
  for (const auto& p : a.pieces) {
    Matrix one;
    for (const auto& r : p.cone.span().rays)
      if (!whole.contains(negated(r), options.method)) one.push_back(r);
    h.position_unidirectional.push_back(std::move(one));
  }
  h.force_bidirectional = force_set.span().lines;
  h.force_unidirectional = force_set.span().rays;
  return h;
}

ContactWrenches contact_wrench_tree(const Scene& scene) {
  validate(scene);
  ContactWrenches t;
  t.dof = dof(scene.space);
  for (const auto& c : scene.contacts) {
    const Rational mu = c.friction ? *c.friction : Rational(0);
    std::vector<Matrix> per_normal;
    for (const auto& n : c.normals) {
      Matrix w;
      for (const auto& f : friction_edges(scene.space, n, mu, scene.edges_of(c)))
        w.push_back(wrench(scene.space, c.point, f));
      per_normal.push_back(std::move(w));
    }
    if (c.combine == Combine::all || per_normal.size() == 1) {
      for (auto& w : per_normal) t.common.insert(t.common.end(), w.begin(), w.end());
    } else {
      t.choices_total *= static_cast<unsigned long>(per_normal.size());
      t.levels.push_back(std::move(per_normal));
    }
  }
  return t;
}

Matrix contact_wrenches(const Scene& scene) {
  ContactWrenches t = contact_wrench_tree(scene);
  Matrix w = std::move(t.common);
  for (const auto& level : t.levels)
    for (const auto& alt : level) w.insert(w.end(), alt.begin(), alt.end());
  return w;
}

namespace {

// Depth-first walk over the choices of the "any" contacts' normals. At each node the
// wrenches so far are tested: if they positively span R^dof (face{W} = {0}), every choice
// below does too, and the branch is cut with Gordan's certificate (cut(choice, nz)); a leaf
// that does not is given to open_leaf(choice, wrenches, nz), which returns false to stop.
template <class Cut, class OpenLeaf>
std::size_t walk_choices(const ContactWrenches& t, const AnalysisOptions& options, bool certify,
                         Cut cut, OpenLeaf open_leaf) {
  std::size_t examined = 0;
  std::vector<std::size_t> choice;
  Matrix wrenches = t.common;
  bool stop = false;
  auto rec = [&](auto&& self, std::size_t level) -> void {
    if (stop) return;
    if (++examined > options.max_pieces)
      throw LimitError("the contact wrench cone needs more than " +
                       std::to_string(options.max_pieces) +
                       " choices of the \"any\" contacts' normals examined; raise the limit "
                       "(--max-pieces) to go on");
    check_time_limit("the contact wrench cone");
    const Cone polar = Cone::from_face(FaceForm{t.dof, wrenches, {}});
    NonzeroResult nz;
    if (certify || options.method == Method::lp) {
      nz = is_nonzero(polar, options.method);
    } else {
      const SpanForm& s = polar.span();
      nz.nonzero = !s.rays.empty() || !s.lines.empty();
    }
    if (!nz.nonzero) {
      cut(choice, std::move(nz));
      return;
    }
    if (level == t.levels.size()) {
      if (!open_leaf(choice, wrenches, nz)) stop = true;
      return;
    }
    for (std::size_t k = 0; k < t.levels[level].size() && !stop; ++k) {
      choice.push_back(k);
      const Matrix& alt = t.levels[level][k];
      wrenches.insert(wrenches.end(), alt.begin(), alt.end());
      self(self, level + 1);
      wrenches.resize(wrenches.size() - alt.size());
      choice.pop_back();
    }
  };
  rec(rec, 0);
  return examined;
}

}  // namespace

Cone contact_wrench_cone(const Scene& scene, const AnalysisOptions& options) {
  const ContactWrenches t = contact_wrench_tree(scene);
  if (t.levels.empty()) return Cone::from_span(SpanForm{t.dof, t.common, {}});
  // the intersection of the choices' cones: their face rows together (each row once)
  std::set<Vector> rows;
  walk_choices(
      t, options, /*certify=*/false, [](const std::vector<std::size_t>&, NonzeroResult&&) {},
      [&](const std::vector<std::size_t>&, const Matrix& wrenches, const NonzeroResult&) {
        const Cone piece = Cone::from_span(SpanForm{t.dof, wrenches, {}});
        const FaceForm& f = piece.face();
        rows.insert(f.inequalities.begin(), f.inequalities.end());
        for (const auto& e : f.equalities) {
          rows.insert(e);
          rows.insert(negated(e));
        }
        return true;
      });
  return Cone::from_face(FaceForm{t.dof, Matrix(rows.begin(), rows.end()), {}});
}

ForceClosure force_closure(const Scene& scene, const AnalysisOptions& options) {
  const ContactWrenches t = contact_wrench_tree(scene);
  ForceClosure out;
  out.closed = true;
  out.choices_examined = walk_choices(
      t, options, /*certify=*/true,
      [&](const std::vector<std::size_t>& choice, NonzeroResult&& nz) {
        out.certificates.push_back(ClosureCertificate{choice, std::move(nz)});
      },
      [&](const std::vector<std::size_t>& choice, const Matrix&, const NonzeroResult& nz) {
        out.closed = false;
        out.unbalanced_wrench = nz.element;
        out.unbalanced_choice = choice;
        return false;
      });
  if (!out.closed) out.certificates.clear();
  return out;
}

}  // namespace polycone
