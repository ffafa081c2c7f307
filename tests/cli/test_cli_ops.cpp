// Golden tests of the cone subcommands of the polycone CLI: dual, intersect, sum, project,
// info and test. Runs the built binary on the cones in cones/ and checks exit codes
// (CONVENTIONS.md 4), outputs and, exactly, every certificate the tests print.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>
#include <vector>

#include "cone_checks.hpp"
#include "polycone/linalg/elimination.hpp"

namespace polycone {
namespace {

// ---- Hirai & Asada, Fig. 5 ----

TEST(CliFig5, EachPieceIsTheRayPlusX) {
  for (const std::string piece : {"fig5_A1.ine", "fig5_A2.ine"}) {
    for (const std::string method : {"auto", "lp", "conversion"}) {
      const CliRun run = ops({"test", "equal", piece, "fig5_ray.ext", "--method", method});
      EXPECT_EQ(run.code, 0) << piece << " " << method << "\n" << run.out << run.err;
      EXPECT_EQ(first_line(run.out), "yes");
    }
  }
}

TEST(CliFig5, ForceSetIsTheHalfSpaceOfMinusX) {
  // F = (A1 + A2)* (eq. 31): A1 + A2 = span{[1,0,0]}, so F = face{[1,0,0]}.
  const TempFile sum("fig5_sum.ext");
  const CliRun summed = ops({"sum", "fig5_A1.ine", "fig5_A2.ine", "-o", sum.path.string()});
  ASSERT_EQ(summed.code, 0) << summed.err;
  EXPECT_EQ(summed.out, "");
  const io::CddMatrix v = parse(slurp(sum.path));
  EXPECT_EQ(v.representation, io::Representation::V);
  EXPECT_EQ(v.rows.size(), 2u);  // the two pieces' rays, not minimized
  EXPECT_EQ(directions(v), (std::set<RVector>{vec({0, 1, 0, 0})}));

  const CliRun raw = ops({"dual", sum.path.string()});
  ASSERT_EQ(raw.code, 0) << raw.err;
  const io::CddMatrix raw_h = parse(raw.out);
  EXPECT_EQ(raw_h.representation, io::Representation::H);
  EXPECT_EQ(raw_h.rows, (std::vector<RVector>{vec({0, -1, 0, 0}), vec({0, -1, 0, 0})}));

  const TempFile force("fig5_force.ine");
  const CliRun minimal = ops({"dual", sum.path.string(), "--minimal", "-o", force.path.string()});
  ASSERT_EQ(minimal.code, 0) << minimal.err;
  const io::CddMatrix h = parse(slurp(force.path));
  EXPECT_EQ(h.representation, io::Representation::H);
  EXPECT_TRUE(h.linearity.empty());
  EXPECT_EQ(h.rows, (std::vector<RVector>{vec({0, -1, 0, 0})}));

  // convert agrees: F = span{[-1,0,0]} + lin{[0,1,0], [0,0,1]}, and back to the same row.
  const CliRun to_v = ops({"convert", force.path.string()});
  ASSERT_EQ(to_v.code, 0) << to_v.err;
  EXPECT_EQ(parse(to_v.out).linearity.size(), 2u);
  const TempFile force_v("fig5_force.ext");
  std::ofstream(force_v.path) << to_v.out;
  const CliRun back = ops({"convert", force_v.path.string()});
  ASSERT_EQ(back.code, 0) << back.err;
  EXPECT_EQ(parse(back.out).rows, (std::vector<RVector>{vec({0, -1, 0, 0})}));
}

TEST(CliFig5, IntersectionOfThePiecesIsTheRay) {
  const TempFile both("fig5_both.ine");
  ASSERT_EQ(ops({"intersect", "fig5_A1.ine", "fig5_A2.ine", "-o", both.path.string()}).code, 0);
  EXPECT_EQ(parse(slurp(both.path)).rows.size(), 8u);  // the rows of both, eq. (21)
  EXPECT_EQ(ops({"test", "equal", both.path.string(), "fig5_ray.ext"}).code, 0);
}

TEST(CliFig5, InfoOfA1) {
  const CliRun run = ops({"info", "fig5_A1.ine"});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.out,
            "fig5_A1.ine: a cone in R^3\n"
            "dimension: 1\n"
            "lineality dimension: 0\n"
            "pointed: yes\n"
            "extreme rays: 1\n"
            "facets: 1\n"
            "implicit equalities: 2\n"
            "relative interior point: 1 0 0\n");
}

TEST(CliFig5, A1IsAccessibleAlongPlusXOnly) {
  const CliRun yes = ops({"test", "nonzero", "fig5_A1.ine", "--json"});
  ASSERT_EQ(yes.code, 0) << yes.err;
  EXPECT_EQ(vector_of(json_of(yes)["certificate"]["element"]), vec({1, 0, 0}));
  EXPECT_EQ(ops({"test", "contains", "fig5_A1.ine", "--vector", "2 0 0"}).code, 0);
  EXPECT_EQ(ops({"test", "contains", "fig5_A1.ine", "--vector", "2 0 1/1000"}).code, 1);
}

// ---- dual ----

TEST(CliDual, FaceFileBecomesSpanOfTheSameVectors) {
  const CliRun run = ops({"dual", "orthant.ine"});
  ASSERT_EQ(run.code, 0) << run.err;
  const io::CddMatrix v = parse(run.out);
  EXPECT_EQ(v.representation, io::Representation::V);
  // rows `0 c` of the H file are the face vectors a = -c: the same vectors, in order.
  EXPECT_EQ(v.rows,
            (std::vector<RVector>{vec({0, -1, 0, 0}), vec({0, 0, -1, 0}), vec({0, 0, 0, -1})}));
}

TEST(CliDual, LinesBecomeEqualitiesAndBack) {
  const CliRun run = ops({"dual", "slab.ext"});
  ASSERT_EQ(run.code, 0) << run.err;
  const io::CddMatrix h = parse(run.out);
  EXPECT_EQ(h.representation, io::Representation::H);
  EXPECT_EQ(h.rows, (std::vector<RVector>{vec({0, -1, 0, 0}), vec({0, 0, -1, 0})}));
  EXPECT_EQ(h.linearity, (std::vector<std::size_t>{1}));
  const TempFile polar("slab_polar.ine");
  std::ofstream(polar.path) << run.out;
  const CliRun twice = ops({"dual", polar.path.string()});
  ASSERT_EQ(twice.code, 0) << twice.err;
  const io::CddMatrix v = parse(twice.out);
  EXPECT_EQ(v.rows, cone_file("slab.ext").rows);
  EXPECT_EQ(v.linearity, cone_file("slab.ext").linearity);
}

TEST(CliDual, MinimalFormOfTheSquareCone) {
  // span{u}* = face{u}: the four edges of the square cone are the facets of its polar, and
  // its facet normals the polar's edges; --minimal keeps them all (none is redundant).
  const CliRun h = ops({"dual", "square.ext", "--minimal"});
  ASSERT_EQ(h.code, 0) << h.err;
  std::set<RVector> edges_as_faces;
  for (const RVector& u : generators(cone_file("square.ext"))) {
    edges_as_faces.insert({0, -u[0], -u[1], -u[2]});  // face vector u is the row `0 -u`
  }
  EXPECT_EQ(directions(parse(h.out)), edges_as_faces);
  const CliRun v = ops({"dual", "square.ine", "--minimal"});
  ASSERT_EQ(v.code, 0) << v.err;
  std::set<RVector> normals_as_rays;
  for (const RVector& a : face_vectors(cone_file("square.ine"), false)) {
    normals_as_rays.insert({0, a[0], a[1], a[2]});
  }
  EXPECT_EQ(directions(parse(v.out)), normals_as_rays);
}

TEST(CliDual, ZeroAndWholeSpaceRoundTrip) {
  const CliRun whole = ops({"dual", "zero.ext"});
  ASSERT_EQ(whole.code, 0) << whole.err;
  const io::CddMatrix h = parse(whole.out);
  EXPECT_EQ(h.representation, io::Representation::H);
  EXPECT_TRUE(h.rows.empty());
  EXPECT_EQ(h.cols, 4u);
  const TempFile file("whole.ine");
  std::ofstream(file.path) << whole.out;
  const CliRun zero = ops({"dual", file.path.string()});
  ASSERT_EQ(zero.code, 0) << zero.err;
  const TempFile zero_file("zero_again.ext");
  std::ofstream(zero_file.path) << zero.out;
  // {0} is written as the origin point, as cddlib does; it reads back as the cone {0}.
  EXPECT_EQ(parse(zero.out).rows, (std::vector<RVector>{vec({1, 0, 0, 0})}));
  EXPECT_EQ(ops({"test", "nonzero", zero_file.path.string()}).code, 1);
  EXPECT_EQ(ops({"test", "equal", zero_file.path.string(), "zero.ine"}).code, 0);
}

// ---- intersect, sum ----

TEST(CliIntersect, OrthantAndSquareCone) {
  const CliRun raw = ops({"intersect", "orthant.ine", "square.ext"});
  ASSERT_EQ(raw.code, 0) << raw.err;
  EXPECT_EQ(parse(raw.out).representation, io::Representation::H);
  EXPECT_EQ(parse(raw.out).rows.size(), 3u + 4u);  // orthant's rows + the square's facets
  const CliRun minimal = ops({"intersect", "orthant.ine", "square.ext", "--minimal"});
  ASSERT_EQ(minimal.code, 0) << minimal.err;
  // x, y >= 0 and z >= x, z >= y: z >= 0 is implied, so 4 facets.
  EXPECT_EQ(directions(parse(minimal.out)),
            (std::set<RVector>{vec({0, 1, 0, 0}), vec({0, 0, 1, 0}), vec({0, -1, 0, 1}),
                               vec({0, 0, -1, 1})}));
}

TEST(CliSum, RayAndItsOppositeMakeALine) {
  const CliRun raw = ops({"sum", "fig5_ray.ext", "minus_x.ext"});
  ASSERT_EQ(raw.code, 0) << raw.err;
  EXPECT_EQ(parse(raw.out).rows, (std::vector<RVector>{vec({0, 1, 0, 0}), vec({0, -1, 0, 0})}));
  EXPECT_TRUE(parse(raw.out).linearity.empty());
  const CliRun minimal = ops({"sum", "fig5_ray.ext", "minus_x.ext", "--minimal"});
  ASSERT_EQ(minimal.code, 0) << minimal.err;
  const io::CddMatrix v = parse(minimal.out);
  EXPECT_EQ(v.representation, io::Representation::V);
  EXPECT_EQ(v.rows, (std::vector<RVector>{vec({0, 1, 0, 0})}));
  EXPECT_EQ(v.linearity, (std::vector<std::size_t>{0}));
}

TEST(CliSum, OfFaceFilesConvertsThem) {
  const CliRun run = ops({"sum", "orthant.ine", "zero.ine", "--minimal"});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(directions(parse(run.out)), directions(cone_file("orthant.ext")));
}

// ---- project ----

TEST(CliProject, KeepsTheCoordinatesInOrder) {
  const CliRun raw = ops({"project", "orthant.ext", "--coords", "0 2"});
  ASSERT_EQ(raw.code, 0) << raw.err;
  EXPECT_EQ(parse(raw.out).rows,
            (std::vector<RVector>{vec({0, 1, 0}), vec({0, 0, 0}), vec({0, 0, 1})}));
  const CliRun minimal = ops({"project", "orthant.ext", "--coords", "0 2", "--minimal"});
  ASSERT_EQ(minimal.code, 0) << minimal.err;
  EXPECT_EQ(directions(parse(minimal.out)), (std::set<RVector>{vec({0, 1, 0}), vec({0, 0, 1})}));
}

TEST(CliProject, FaceFormOfTheImage) {
  // (z, x) of the square cone: z >= |x|, i.e. z - x >= 0 and z + x >= 0.
  const CliRun run = ops({"project", "square.ine", "--coords", "2,0", "--face"});
  ASSERT_EQ(run.code, 0) << run.err;
  const io::CddMatrix h = parse(run.out);
  EXPECT_EQ(h.representation, io::Representation::H);
  EXPECT_EQ(directions(h), (std::set<RVector>{vec({0, 1, -1}), vec({0, 1, 1})}));
}

TEST(CliProject, OntoAPlaneFillsIt) {
  const CliRun face = ops({"project", "square.ext", "--coords", "0 1", "--face"});
  ASSERT_EQ(face.code, 0) << face.err;
  EXPECT_TRUE(parse(face.out).rows.empty());  // the whole plane: no rows
  const CliRun span = ops({"project", "square.ext", "--coords", "0 1", "--minimal"});
  ASSERT_EQ(span.code, 0) << span.err;
  EXPECT_EQ(parse(span.out).linearity.size(), 2u);
}

// ---- info ----

TEST(CliInfo, JsonOfAConeWithALine) {
  const CliRun run = ops({"info", "slab.ext", "--json"});
  ASSERT_EQ(run.code, 0) << run.err;
  const Json j = json_of(run);
  EXPECT_EQ(j["ambient_dimension"], 3);
  EXPECT_EQ(j["dimension"], 2);
  EXPECT_EQ(j["lineality_dimension"], 1);
  EXPECT_EQ(j["pointed"], false);
  EXPECT_EQ(j["extreme_rays"], 1);
  EXPECT_EQ(j["facets"], 1);
  EXPECT_EQ(j["implicit_equalities"], 1);
  EXPECT_EQ(matrix_of(j["cone"]["lines"]), (std::vector<RVector>{vec({0, 1, 0})}));
}

TEST(CliInfo, InteriorPointIsStrictlyInside) {
  for (const std::string file : {"square.ine", "square.ext", "slab.ext", "fig5_A1.ine"}) {
    const CliRun run = ops({"info", file, "--json"});
    ASSERT_EQ(run.code, 0) << run.err;
    const Json j = json_of(run);
    const RVector x = vector_of(j["relative_interior_point"]);
    for (const RVector& a : matrix_of(j["cone"]["faces"])) EXPECT_LT(dot(a, x), 0) << file;
    for (const RVector& e : matrix_of(j["cone"]["equalities"])) EXPECT_EQ(dot(e, x), 0) << file;
  }
  const Json square = json_of(ops({"info", "square.ine", "--json"}));
  EXPECT_EQ(square["facets"], 4);
  EXPECT_EQ(square["extreme_rays"], 4);
  EXPECT_EQ(square["pointed"], true);
}

TEST(CliInfo, ZeroCone) {
  const Json j = json_of(ops({"info", "zero.ine", "--json"}));
  EXPECT_EQ(j["dimension"], 0);
  EXPECT_EQ(j["extreme_rays"], 0);
  EXPECT_EQ(j["implicit_equalities"], 3);
  EXPECT_EQ(vector_of(j["relative_interior_point"]), vec({0, 0, 0}));
}

// ---- test nonzero ----

TEST(CliNonzero, YesGivesAnElementOfTheCone) {
  for (const std::string method : {"auto", "lp", "conversion"}) {
    const CliRun run = ops({"test", "nonzero", "square.ine", "--method", method, "--json"});
    ASSERT_EQ(run.code, 0) << run.err;
    const Json j = json_of(run);
    EXPECT_EQ(j["answer"], "yes");
    EXPECT_EQ(j["nonzero"], true);
    const RVector x = vector_of(j["certificate"]["element"]);
    EXPECT_NE(x, vec({0, 0, 0}));
    EXPECT_TRUE(satisfies("square.ine", x)) << method;
  }
  EXPECT_EQ(first_line(ops({"test", "nonzero", "slab.ext"}).out), "yes");
}

// Gordan: y > 0, sum y_i a_i + sum z_j e_j = 0, and the rows have rank n.
void expect_gordan(const std::string& file, const std::string& method) {
  const CliRun run = ops({"test", "nonzero", file, "--method", method, "--json"});
  ASSERT_EQ(run.code, 1) << file << " " << method << "\n" << run.err;
  const Json j = json_of(run);
  EXPECT_EQ(j["answer"], "no");
  const Json& g = j["certificate"]["gordan"];
  const std::vector<RVector> rows = matrix_of(g["rows"]);
  const std::vector<RVector> equalities = matrix_of(g["equality_rows"]);
  const RVector y = vector_of(g["multipliers"]);
  const RVector z = vector_of(g["equality_multipliers"]);
  ASSERT_EQ(rows.size(), y.size());
  ASSERT_EQ(equalities.size(), z.size());
  RVector sum(3, Rational(0));
  Matrix all;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_GT(y[i], 0) << file;
    for (std::size_t k = 0; k < 3; ++k) sum[k] += y[i] * rows[i][k];
    all.push_back(primitive_integer_vector(rows[i]));
  }
  for (std::size_t j2 = 0; j2 < equalities.size(); ++j2) {
    for (std::size_t k = 0; k < 3; ++k) sum[k] += z[j2] * equalities[j2][k];
    all.push_back(primitive_integer_vector(equalities[j2]));
  }
  EXPECT_EQ(sum, vec({0, 0, 0})) << file << " " << method;
  EXPECT_EQ(rank(all, 3), 3u) << file;
  EXPECT_EQ(g["rank"], 3);
}

TEST(CliNonzero, NoGivesGordanMultipliers) {
  for (const std::string method : {"auto", "lp", "conversion"}) {
    expect_gordan("zero.ine", method);
    expect_gordan("zero_eq.ine", method);
    expect_gordan("zero.ext", method);
  }
  // On the file's own rows, all four with multiplier 1.
  const Json j = json_of(ops({"test", "nonzero", "zero.ine", "--json"}));
  EXPECT_EQ(matrix_of(j["certificate"]["gordan"]["rows"]),
            face_vectors(cone_file("zero.ine"), false));
  const CliRun text = ops({"test", "nonzero", "zero.ine"});
  EXPECT_EQ(text.code, 1);
  EXPECT_EQ(first_line(text.out), "no");
  EXPECT_NE(text.out.find("y = 1  a = (-1 -1 -1)"), std::string::npos) << text.out;
}

// ---- test contains ----

// r = sum lambda_i u_i + sum mu_j l_j with lambda >= 0, over the printed generators.
void expect_combination(const Json& j, const RVector& r) {
  const Json& c = j["certificate"];
  const std::vector<RVector> rays = matrix_of(c["generators"]["rays"]);
  const std::vector<RVector> lines = matrix_of(c["generators"]["lines"]);
  const RVector lambda = vector_of(c["ray_coefficients"]);
  const RVector mu = vector_of(c["line_coefficients"]);
  ASSERT_EQ(rays.size(), lambda.size());
  ASSERT_EQ(lines.size(), mu.size());
  RVector sum(r.size(), Rational(0));
  for (std::size_t i = 0; i < rays.size(); ++i) {
    EXPECT_GE(lambda[i], 0);
    for (std::size_t k = 0; k < r.size(); ++k) sum[k] += lambda[i] * rays[i][k];
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    for (std::size_t k = 0; k < r.size(); ++k) sum[k] += mu[i] * lines[i][k];
  }
  EXPECT_EQ(sum, r);
  EXPECT_EQ(vector_of(j["vector"]), r);
}

TEST(CliContains, YesOnASpanFormReproducesTheVector) {
  // Decimals and fractions are exact: the coefficients give r itself, not a multiple.
  const CliRun run = ops({"test", "contains", "square.ext", "--vector", "0 1/2 0.75", "--json"});
  ASSERT_EQ(run.code, 0) << run.err;
  const Json j = json_of(run);
  EXPECT_EQ(j["answer"], "yes");
  RVector r = vec({0, 0, 0});
  r[1] = Rational(1, 2);
  r[2] = Rational(3, 4);
  expect_combination(j, r);
  EXPECT_EQ(matrix_of(j["certificate"]["generators"]["rays"]), generators(cone_file("square.ext")));

  const CliRun line = ops({"test", "contains", "slab.ext", "--vector", "2,-3,0", "--json"});
  ASSERT_EQ(line.code, 0) << line.err;
  expect_combination(json_of(line), vec({2, -3, 0}));
}

TEST(CliContains, NoGivesASeparatingFaceVector) {
  for (const std::string file : {"square.ext", "square.ine"}) {
    for (const std::string method : {"auto", "lp", "conversion"}) {
      const CliRun run =
          ops({"test", "contains", file, "--vector", "1 0 1/2", "--method", method, "--json"});
      ASSERT_EQ(run.code, 1) << file << " " << method << "\n" << run.err;
      const Json j = json_of(run);
      EXPECT_EQ(j["answer"], "no");
      const RVector a = vector_of(j["certificate"]["separating"]);
      RVector r = vec({1, 0, 0});
      r[2] = Rational(1, 2);
      EXPECT_GT(dot(a, r), 0) << file << " " << method;
      EXPECT_EQ(rational_of(j["certificate"]["dot"]), dot(a, r));
      // a is a face vector of the cone: a . u <= 0 on every generator.
      for (const RVector& u : generators(cone_file("square.ext"))) EXPECT_LE(dot(a, u), 0);
    }
  }
}

TEST(CliContains, YesOnAFaceForm) {
  const CliRun run = ops({"test", "contains", "square.ine", "--vector", "1 0 2", "--json"});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(json_of(run)["certificate"]["satisfies_every_row"], true);
  const CliRun text = ops({"test", "contains", "square.ine", "--vector", "1 0 2"});
  EXPECT_EQ(text.out, "yes\nr = (1 0 2) satisfies every row of the face form of square.ine\n");
}

// ---- test subset, equal ----

TEST(CliSubset, YesAndNo) {
  const CliRun yes = ops({"test", "subset", "fig5_A1.ine", "orthant.ine"});
  EXPECT_EQ(yes.code, 0) << yes.err;
  EXPECT_EQ(first_line(yes.out), "yes");
  const CliRun no = ops({"test", "subset", "orthant.ine", "fig5_A1.ine", "--json"});
  ASSERT_EQ(no.code, 1) << no.err;
  const Json j = json_of(no);
  const RVector w = vector_of(j["certificate"]["witness"]);
  const RVector a = vector_of(j["certificate"]["separating"]);
  EXPECT_TRUE(satisfies("orthant.ine", w));  // w is in A
  EXPECT_LE(dot(a, vec({1, 0, 0})), 0);      // a is a face vector of B = span{[1,0,0]}
  EXPECT_GT(dot(a, w), 0);                   // that excludes w
}

// The failing inclusion X in Y: w is in X (checked on the H file first_h), and a is a face
// vector of Y (a . u <= 0 on Y's generators) with a . w > 0.
void expect_not_equal(const std::string& a_file, const std::string& b_file, bool a_not_in_b,
                      const std::string& first_h, const std::string& second_v) {
  for (const std::string method : {"auto", "lp", "conversion"}) {
    const CliRun run = ops({"test", "equal", a_file, b_file, "--method", method, "--json"});
    ASSERT_EQ(run.code, 1) << run.err;
    const Json j = json_of(run);
    EXPECT_EQ(j["equal"], false);
    EXPECT_EQ(j["certificate"]["a_not_in_b"], a_not_in_b) << method;
    const RVector w = vector_of(j["certificate"]["witness"]);
    const RVector a = vector_of(j["certificate"]["separating"]);
    EXPECT_TRUE(satisfies(first_h, w)) << method;
    EXPECT_GT(dot(a, w), 0);
    for (const RVector& u : generators(cone_file(second_v))) EXPECT_LE(dot(a, u), 0);
  }
}

TEST(CliEqual, YesAndEitherInclusionFailing) {
  for (const std::string method : {"auto", "lp", "conversion"}) {
    EXPECT_EQ(ops({"test", "equal", "square.ine", "square.ext", "--method", method}).code, 0);
    EXPECT_EQ(ops({"test", "equal", "orthant.ext", "orthant.ine", "--method", method}).code, 0);
  }
  // The square cone is not in the orthant: w in the square, a face vector of the orthant.
  expect_not_equal("square.ext", "orthant.ine", true, "square.ine", "orthant.ext");
  // The ray +x is in the orthant but not conversely: w in the orthant, a a face of the ray.
  expect_not_equal("fig5_ray.ext", "orthant.ext", false, "orthant.ine", "fig5_ray.ext");
  const CliRun text = ops({"test", "equal", "fig5_ray.ext", "orthant.ext"});
  EXPECT_EQ(first_line(text.out), "no");
  EXPECT_NE(text.out.find("orthant.ext is not contained in fig5_ray.ext"), std::string::npos)
      << text.out;
}

TEST(CliEqual, OriginPointIsAcceptedAsTheApex) {
  EXPECT_EQ(ops({"test", "equal", "origin_and_ray.ext", "fig5_ray.ext"}).code, 0);
}

// ---- bad inputs ----

void expect_bad(const std::vector<std::string>& args, const std::string& pattern) {
  const CliRun run = ops(args);
  std::string joined;
  for (const std::string& a : args) joined += " " + a;
  SCOPED_TRACE("polycone" + joined);
  expect_one_line_error(run, 2);
  EXPECT_TRUE(std::regex_search(run.err, std::regex(pattern)))
      << "stderr:   " << run.err << "expected: " << pattern;
}

TEST(CliBadInput, MismatchedDimensionsNameBothFiles) {
  const std::string message =
      "^polycone: orthant\\.ine is a cone in R\\^3 but quadrant2\\.ine is a cone in R\\^2: ";
  for (const std::string command : {"intersect", "sum"}) {
    expect_bad({command, "orthant.ine", "quadrant2.ine"}, message);
  }
  expect_bad({"test", "subset", "orthant.ine", "quadrant2.ine"}, message);
  expect_bad({"test", "equal", "orthant.ine", "quadrant2.ine"}, message);
}

TEST(CliBadInput, Vector) {
  expect_bad({"test", "contains", "orthant.ine", "--vector", "1 2"},
             "^polycone: --vector has 2 numbers but orthant\\.ine is a cone in R\\^3");
  expect_bad({"test", "contains", "orthant.ine", "--vector", "1 2 3 4"},
             "--vector has 4 numbers but orthant\\.ine is a cone in R\\^3");
  expect_bad({"test", "contains", "orthant.ine", "--vector", "1 x 3"},
             "^polycone: --vector: 'x' is not a number \\(entry 2");
  expect_bad({"test", "contains", "orthant.ine", "--vector", "1 1/0 3"}, "'1/0' is not a number");
  expect_bad({"test", "contains", "orthant.ine", "--vector", "1 nan 3"}, "'nan' is not a number");
}

TEST(CliBadInput, PolyhedraAreForConvert) {
  const std::string polytope =
      "^polycone: polytope\\.ine: expected a cone \\(homogeneous cdd file: first column all "
      "zero\\); polytopes and polyhedra are for `polycone convert`";
  expect_bad({"dual", "polytope.ine"}, polytope);
  expect_bad({"info", "polytope.ine"}, polytope);
  expect_bad({"project", "polytope.ine", "--coords", "0"}, polytope);
  expect_bad({"intersect", "orthant.ine", "polytope.ine"}, polytope);
  expect_bad({"test", "nonzero", "polytope.ine"}, polytope);
  expect_bad({"test", "contains", "polytope.ine", "--vector", "0 0"}, polytope);
  expect_bad({"test", "subset", "polyhedron.ext", "orthant.ext"},
             "^polycone: polyhedron\\.ext: expected a cone .*\\(row 3 begins with 1\\)");
}

TEST(CliBadInput, MissingFile) {
  expect_bad({"info", "no_such.ine"}, "^polycone: no_such\\.ine: cannot open");
  expect_bad({"test", "subset", "orthant.ine", "no_such.ext"},
             "^polycone: no_such\\.ext: cannot open");
  expect_bad({"sum", "no_such.ext", "orthant.ine"}, "^polycone: no_such\\.ext: cannot open");
}

TEST(CliBadInput, Coordinates) {
  expect_bad(
      {"project", "orthant.ext", "--coords", "0 3"},
      "coordinate 3 is out of range: orthant\\.ext is a cone in R\\^3, coordinates 0\\.\\.2");
  expect_bad({"project", "orthant.ext", "--coords", "1 1"}, "coordinate 1 is repeated");
  expect_bad({"project", "orthant.ext", "--coords", "-1"}, "'-1' is not a coordinate index");
  expect_bad({"project", "orthant.ext", "--coords", ""}, "at least one coordinate");
}

TEST(CliBadInput, FailedRunWritesNothing) {
  const TempFile out("not_written.ine");
  expect_bad({"intersect", "orthant.ine", "quadrant2.ine", "-o", out.path.string()}, "R\\^2");
  EXPECT_FALSE(fs::exists(out.path));
  expect_bad({"dual", "orthant.ine", "-o", "/nonexistent/dir/out.ext"},
             "/nonexistent/dir/out\\.ext: cannot open for writing");
}

TEST(CliUsage, ErrorsAreExitCode2AndHelpListsTheCommands) {
  const std::vector<std::vector<std::string>> bad_usages = {
      {"test"},
      {"test", "nonzero"},
      {"test", "contains", "orthant.ine"},
      {"test", "subset", "orthant.ine"},
      {"test", "nonzero", "orthant.ine", "--method", "magic"},
      {"intersect", "orthant.ine"},
      {"project", "orthant.ine"},
      {"dual", "orthant.ine", "square.ine"},
  };
  for (const std::vector<std::string>& args : bad_usages) {
    const CliRun run = ops(args);
    EXPECT_EQ(run.code, 2) << args.front() << "\n" << run.err;
    EXPECT_EQ(run.out, "");
    EXPECT_EQ(run.err.rfind("polycone: ", 0), 0u) << run.err;
  }
  const CliRun help = ops({"--help"});
  EXPECT_EQ(help.code, 0);
  for (const std::string command : {"dual", "intersect", "sum", "project", "info", "test"}) {
    EXPECT_NE(help.out.find("\n  " + command + " "), std::string::npos) << command;
  }
}

}  // namespace
}  // namespace polycone
