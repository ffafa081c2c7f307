#include "polycone/analysis/forces.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "choice_walk.hpp"
#include "displacement_walk.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/cone/operations.hpp"
#include "polycone/contact/friction.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/linalg/elimination.hpp"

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
                     std::to_string(options.max_pieces) + "; raise it (" +
                     option_key("max_pieces") + ") to go on");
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

namespace {

// contact_wrench_tree() on a validated scene.
ChoiceTree wrench_tree(const Scene& scene, FrictionPyramid pyramid = FrictionPyramid::inscribed,
                       const std::vector<std::size_t>& edges = {}) {
  if (!edges.empty() && edges.size() != scene.contacts.size())
    throw InputError("contact_wrench_tree: " + std::to_string(edges.size()) + " edge counts for " +
                     std::to_string(scene.contacts.size()) + " contacts");
  return detail::build_choice_tree(scene, [&](std::size_t i, const Contact& c, const auto& n) {
    const Rational mu = c.friction ? *c.friction : Rational(0);
    const std::size_t k = edges.empty() ? scene.edges_of(c) : edges[i];
    const Rational gamma = c.torsion_of();
    std::vector<std::vector<Rational>> forces;
    if (pyramid == FrictionPyramid::circumscribed && scene.space == Space::spatial && mu > 0) {
      for (const auto& f : circumscribed_friction_edges(n, mu, k))
        forces.emplace_back(f.begin(), f.end());
    } else {
      forces = friction_edges(scene.space, n, mu, k);
    }
    Matrix w;
    for (const auto& f : forces) {
      if (gamma > 0) {
        for (int sign : {1, -1})
          w.push_back(primitive_integer_vector(soft_wrench(c.point, f, n, gamma * sign)));
      } else {
        w.push_back(wrench_direction(scene.space, c.point, f));
      }
    }
    return w;
  });
}

}  // namespace

ChoiceTree contact_wrench_tree(const Scene& scene, FrictionPyramid pyramid,
                               const std::vector<std::size_t>& edges) {
  validate(scene);
  return wrench_tree(scene, pyramid, edges);
}

Matrix contact_wrenches(const Scene& scene) {
  validate(scene);
  ChoiceTree t = wrench_tree(scene);
  Matrix w = std::move(t.common);
  for (const auto& level : t.levels)
    for (const auto& alt : level) w.insert(w.end(), alt.begin(), alt.end());
  return w;
}

std::vector<Rational> soft_wrench(const std::vector<Rational>& point,
                                  const std::vector<Rational>& force,
                                  const std::vector<Rational>& normal, const Rational& torsion) {
  const std::vector<Rational>& x = point;
  const std::vector<Rational>& f = force;
  const std::vector<Rational>& n = normal;
  const Rational fn = f[0] * n[0] + f[1] * n[1] + f[2] * n[2];
  const Rational nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  const Rational t = torsion * fn / nn;  // torsion * (f . n / |n|) * n / |n|
  return {f[0],
          f[1],
          f[2],
          x[1] * f[2] - x[2] * f[1] + t * n[0],
          x[2] * f[0] - x[0] * f[2] + t * n[1],
          x[0] * f[1] - x[1] * f[0] + t * n[2]};
}

namespace {

constexpr const char* kWhat = "the contact wrench cone";

}  // namespace

Cone contact_wrench_cone(const Scene& scene, const AnalysisOptions& options,
                         FrictionPyramid pyramid) {
  validate(scene);
  const ChoiceTree t = wrench_tree(scene, pyramid);
  if (t.levels.empty()) return Cone::from_span(SpanForm{t.dof, t.common, {}});
  // the intersection of the choices' cones: their face rows together (each row once)
  std::set<Vector> rows;
  detail::walk_choices(
      t, options, /*certify=*/false, kWhat,
      [&](const std::vector<std::size_t>&, const Cone&, const Matrix& wrenches,
          const NonzeroResult&) {
        const Cone piece = Cone::from_span(SpanForm{t.dof, wrenches, {}});
        const FaceForm& f = piece.face();
        rows.insert(f.inequalities.begin(), f.inequalities.end());
        for (const auto& e : f.equalities) {
          rows.insert(e);
          rows.insert(negated(e));
        }
        return true;
      },
      [](const std::vector<std::size_t>&, NonzeroResult&&) {});
  return Cone::from_face(FaceForm{t.dof, Matrix(rows.begin(), rows.end()), {}});
}

namespace {

// Force closure on one tree of wrenches (one kind of pyramid): the walk over the choices.
ForceClosure closure_on(const ChoiceTree& t, const AnalysisOptions& options) {
  ForceClosure out;
  out.closed = true;
  out.choices_examined = detail::walk_choices(
      t, options, /*certify=*/true, "force closure",
      [&](const std::vector<std::size_t>& choice, const Cone&, const Matrix&,
          const NonzeroResult& nz) {
        out.closed = false;
        out.unbalanced_wrench = nz.element;
        out.unbalanced_choice = choice;
        return false;
      },
      [&](const std::vector<std::size_t>& choice, NonzeroResult&& nz) {
        out.certificates.push_back(ClosureCertificate{choice, std::move(nz)});
      });
  if (!out.closed) out.certificates.clear();
  return out;
}

bool has_spatial_friction(const Scene& s) {
  if (s.space != Space::spatial) return false;
  for (const auto& c : s.contacts)
    if (c.friction && *c.friction > 0) return true;
  return false;
}

// The normals that a choice of the "any" contacts puts in play at contact i (every normal of
// an "all" contact, the chosen one of an "any" contact).
std::vector<const std::vector<Rational>*> normals_in_play(const Scene& s, std::size_t i,
                                                          const std::vector<std::size_t>& choice,
                                                          std::size_t& level) {
  const Contact& c = s.contacts[i];
  std::vector<const std::vector<Rational>*> out;
  if (c.combine == Combine::any && c.normals.size() > 1) {
    out.push_back(&c.normals[choice.at(level++)]);
  } else {
    for (const auto& n : c.normals) out.push_back(&n);
  }
  return out;
}

// For each contact, does u . [f; x cross f] <= 0 hold on its whole Coulomb cone under the
// choice? (g = u_f + u_m x x; u . w = g . f.) Fills `fails` with the contacts where not.
bool separates_true_cones(const Scene& s, const Vector& u, const std::vector<std::size_t>& choice,
                          std::vector<bool>& fails) {
  const std::vector<Rational> uf{Rational(u[0]), Rational(u[1]), Rational(u[2])};
  const std::vector<Rational> um{Rational(u[3]), Rational(u[4]), Rational(u[5])};
  fails.assign(s.contacts.size(), false);
  bool all = true;
  std::size_t level = 0;
  for (std::size_t i = 0; i < s.contacts.size(); ++i) {
    const Contact& c = s.contacts[i];
    const Rational mu = c.friction ? *c.friction : Rational(0);
    std::vector<Rational> g = cross(um, c.point);
    for (std::size_t j = 0; j < 3; ++j) g[j] += uf[j];
    const Rational gamma = c.torsion_of();
    for (const auto* n : normals_in_play(s, i, choice, level)) {
      // a soft contact's torsion tau n/|n| with |tau| <= gamma f_n adds at most
      // gamma f_n |u_m . n| / |n| = (gamma |u_m . n| / |n|^2) n . f to u . w
      std::vector<Rational> h = g;
      if (gamma > 0) {
        const Rational um_n = um[0] * (*n)[0] + um[1] * (*n)[1] + um[2] * (*n)[2];
        const Rational nn = (*n)[0] * (*n)[0] + (*n)[1] * (*n)[1] + (*n)[2] * (*n)[2];
        const Rational lift = gamma * abs(um_n) / nn;
        for (std::size_t j = 0; j < 3; ++j) h[j] += lift * (*n)[j];
      }
      if (!halfspace_holds_coulomb_cone(h, *n, mu)) {
        fails[i] = true;
        all = false;
      }
    }
  }
  return all;
}

// All contact points on one line (or one point): u = [x_1 x l; l] with l along the line
// gives u . [f; x_i x f] = f . (l x (x_i - x_1)) = 0 for every force at every contact: a
// torque about the line that nothing resists. Returns u, or an empty vector.
Vector collinear_certificate(const Scene& s) {
  const auto& x1 = s.contacts.front().point;
  std::vector<Rational> l;
  for (const auto& c : s.contacts) {
    std::vector<Rational> d{c.point[0] - x1[0], c.point[1] - x1[1], c.point[2] - x1[2]};
    if (d[0] == 0 && d[1] == 0 && d[2] == 0) continue;
    if (l.empty()) {
      l = d;
      continue;
    }
    const auto x = cross(l, d);
    if (x[0] != 0 || x[1] != 0 || x[2] != 0) return {};
  }
  if (l.empty()) {  // one point: any axis through it (one along no soft contact's normal)
    l = {Rational(1), Rational(0), Rational(0)};
    for (const auto& c : s.contacts)
      if (c.torsion_of() > 0) l = cross(c.normals.front(), {Rational(1), Rational(2), Rational(3)});
    if (l[0] == 0 && l[1] == 0 && l[2] == 0) l = {Rational(1), Rational(0), Rational(0)};
  }
  // a soft contact resists the torque about the line unless its normals are orthogonal to it
  for (const auto& c : s.contacts)
    if (c.torsion_of() > 0)
      for (const auto& n : c.normals)
        if (l[0] * n[0] + l[1] * n[1] + l[2] * n[2] != 0) return {};
  const auto m = cross(x1, l);
  return primitive_integer_vector({m[0], m[1], m[2], l[0], l[1], l[2]});
}

// Exact candidates for the boundary (Nguyen's antipodal pair at tan a = mu, where no pyramid
// decides): for two frictional contacts whose normals and connecting line lie in one plane
// with normal p, the torques u = +-[x_i x p; p] about the axis through x_i along p (for the
// pair at the boundary, u . w <= 0 on both whole cones). A candidate that separates every
// true cone is an exact "no".
Vector coplanar_pair_certificate(const Scene& s, const std::vector<std::size_t>& choice) {
  std::vector<std::size_t> frictional;
  for (std::size_t i = 0; i < s.contacts.size(); ++i)
    if (s.contacts[i].friction && *s.contacts[i].friction > 0) frictional.push_back(i);
  std::vector<bool> fails;
  for (std::size_t a = 0; a < frictional.size(); ++a)
    for (std::size_t b = a + 1; b < frictional.size(); ++b) {
      const Contact& ci = s.contacts[frictional[a]];
      const Contact& cj = s.contacts[frictional[b]];
      const std::vector<Rational> line{cj.point[0] - ci.point[0], cj.point[1] - ci.point[1],
                                       cj.point[2] - ci.point[2]};
      if (line[0] == 0 && line[1] == 0 && line[2] == 0) continue;
      // p: the line crossed with a normal that is not along it; every normal must be in the plane
      std::vector<Rational> p;
      bool coplanar = true;
      for (const Contact* c : {&ci, &cj})
        for (const auto& n : c->normals) {
          const auto x = cross(line, n);
          if (x[0] == 0 && x[1] == 0 && x[2] == 0) continue;
          if (p.empty()) {
            p = x;
          } else {
            const auto y = cross(p, x);
            coplanar = coplanar && y[0] == 0 && y[1] == 0 && y[2] == 0;
          }
        }
      if (p.empty() || !coplanar) continue;
      for (int sign : {1, -1}) {
        std::vector<Rational> q{p[0] * sign, p[1] * sign, p[2] * sign};
        const auto m = cross(ci.point, q);
        Vector u = primitive_integer_vector({m[0], m[1], m[2], q[0], q[1], q[2]});
        if (separates_true_cones(s, u, choice, fails)) return u;
      }
    }
  return {};
}

std::size_t largest_friction_edges(const Scene& s, const std::vector<std::size_t>& edges) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < s.contacts.size(); ++i)
    if (s.contacts[i].friction && *s.contacts[i].friction > 0) k = std::max(k, edges[i]);
  return k;
}

}  // namespace

namespace detail {

ForceClosure force_closure_of(const Scene& scene, const AnalysisOptions& options) {
  using Model = AnalysisOptions::FrictionModel;
  if (!has_spatial_friction(scene) || options.friction_model == Model::pyramid) {
    ForceClosure out = closure_on(wrench_tree(scene), options);
    out.model = options.friction_model;
    out.rounds = 1;
    bool friction = false;
    for (const auto& c : scene.contacts) friction = friction || (c.friction && *c.friction > 0);
    bool soft = false;
    for (const auto& c : scene.contacts) soft = soft || c.torsion_of() > 0;
    if (!friction) {
      out.decided_by = soft ? "frictionless (soft contacts' torsion exact)" : "frictionless";
    } else if (scene.space == Space::planar) {
      out.decided_by = "planar friction cones (exact)";
    } else {
      out.decided_by = "inscribed pyramids";
      std::vector<std::size_t> edges;
      for (const auto& c : scene.contacts) edges.push_back(scene.edges_of(c));
      out.friction_edges = largest_friction_edges(scene, edges);
    }
    for (const auto& c : scene.contacts) out.contact_edges.push_back(scene.edges_of(c));
    return out;
  }
  std::vector<std::size_t> edges;
  for (const auto& c : scene.contacts) edges.push_back(scene.edges_of(c));
  if (Vector u = collinear_certificate(scene); !u.empty()) {
    ForceClosure out;
    out.closed = false;
    out.unbalanced_wrench = std::move(u);
    out.decided_by = "collinear contacts (exact)";
    out.friction_edges = largest_friction_edges(scene, edges);
    out.contact_edges = edges;
    return out;
  }
  for (std::size_t round = 1;; ++round) {
    check_time_limit("force closure");
    ForceClosure in = closure_on(wrench_tree(scene, FrictionPyramid::inscribed, edges), options);
    in.rounds = round;
    in.friction_edges = largest_friction_edges(scene, edges);
    in.contact_edges = edges;
    if (in.closed) {
      in.decided_by = "inscribed pyramids";
      return in;
    }
    std::vector<bool> fails;
    if (separates_true_cones(scene, in.unbalanced_wrench, in.unbalanced_choice, fails)) {
      in.decided_by = "the Coulomb cones (exact separating wrench)";
      return in;
    }
    if (Vector u = coplanar_pair_certificate(scene, in.unbalanced_choice); !u.empty()) {
      in.unbalanced_wrench = std::move(u);
      in.decided_by = "the Coulomb cones (exact separating wrench of a coplanar pair)";
      return in;
    }
    // the circumscribed pyramids of the same choice: if they do not close, neither do the cones
    const ChoiceTree out_tree = wrench_tree(scene, FrictionPyramid::circumscribed, edges);
    Matrix w = out_tree.common;
    for (std::size_t l = 0; l < out_tree.levels.size(); ++l) {
      const Matrix& alt = out_tree.levels[l][in.unbalanced_choice.at(l)];
      w.insert(w.end(), alt.begin(), alt.end());
    }
    NonzeroResult nz = is_nonzero(Cone::from_face(FaceForm{out_tree.dof, w, {}}), options.method);
    if (nz.nonzero) {
      in.unbalanced_wrench = nz.element;
      in.decided_by = "circumscribed pyramids";
      return in;
    }
    // refine where the inscribed pyramids' wrench fails on the true cones
    bool refined = false;
    for (std::size_t i = 0; i < edges.size(); ++i)
      if (fails[i] && edges[i] * 2 <= options.max_friction_edges) {
        edges[i] *= 2;
        refined = true;
      }
    if (!refined) {
      in.determined = false;
      in.decided_by = "undetermined";
      in.unbalanced_wrench.clear();
      in.margin = 1 - std::cos(M_PI / static_cast<double>(in.friction_edges));
      return in;
    }
  }
}

}  // namespace detail

ForceClosure force_closure(const Scene& scene, const AnalysisOptions& options) {
  validate(scene);
  return detail::force_closure_of(scene, options);
}

}  // namespace polycone
