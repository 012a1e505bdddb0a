// A synthetic result type is exactly the result's blades: with no trivector
// type declared, op(vector, bivector) gets the 10 blades of grade 3, not a
// synthetic grades_1_3 made for gp(vector, bivector) whose grade-1 fields
// would always be zero.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "expand.hpp"
#include "spec.hpp"

namespace {

const char* kSpec = R"(algebra c3ga
basis no e1 e2 e3 ni
metric no.ni = -1
metric e1.e1 = 1
metric e2.e2 = 1
metric e3.e3 = 1
float double
type vector    = no e1 e2 e3 ni
type pointPair = no^e1 no^e2 no^e3 e1^e2 e2^e3 e3^e1 e1^ni e2^ni e3^ni no^ni
type line      = e1^no^ni e2^no^ni e3^no^ni e2^e3^ni e3^e1^ni e1^e2^ni
function gp vector pointPair
function op vector pointPair
function op pointPair vector
function gp pointPair pointPair
function op pointPair pointPair
function lc vector pointPair
)";

const gaigen::ExpandedFunction& find(const gaigen::Expansion& e, const std::string& name, const std::string& a,
                                     const std::string& b) {
  auto it = std::find_if(e.functions.begin(), e.functions.end(), [&](const gaigen::ExpandedFunction& f) {
    return f.name == name && f.argument_types == std::vector<std::string>{a, b};
  });
  if (it == e.functions.end()) throw std::logic_error(name + "(" + a + ", " + b + ") not expanded");
  return *it;
}

TEST(ResultTypes, SyntheticTypesAreExactlyTheResultsBlades) {
  gaigen::Spec spec = gaigen::parse_spec(kSpec, "result_types.gaspec");
  gaigen::Algebra alg = gaigen::make_algebra(spec);
  gaigen::Expansion e = gaigen::expand(spec, alg);
  // The grades of each product of a general vector and bivector, from the grade rules alone.
  EXPECT_EQ(find(e, "gp", "vector", "pointPair").result_type, "grades_1_3");
  EXPECT_EQ(find(e, "op", "vector", "pointPair").result_type, "grades_3");
  EXPECT_EQ(find(e, "op", "pointPair", "vector").result_type, "grades_3");
  EXPECT_EQ(find(e, "gp", "pointPair", "pointPair").result_type, "grades_0_2_4");
  EXPECT_EQ(find(e, "op", "pointPair", "pointPair").result_type, "grades_4");
  EXPECT_EQ(find(e, "lc", "vector", "pointPair").result_type, "vector");
  // No function writes a field of a synthetic type that is identically zero.
  for (const gaigen::ExpandedFunction& f : e.functions) {
    auto t = std::find_if(e.types.begin(), e.types.end(),
                          [&](const gaigen::TypeSpec& type) { return type.name == f.result_type; });
    if (t == e.types.end() || !t->synthetic) continue;
    for (const gaigen::Terms& field : f.result_fields)
      EXPECT_FALSE(field.empty()) << f.name << "(" << f.argument_types[0] << ", " << f.argument_types[1] << ") -> "
                                  << f.result_type;
  }
}

const gaigen::TypeSpec& type_of(const gaigen::Expansion& e, const std::string& name) {
  auto t =
      std::find_if(e.types.begin(), e.types.end(), [&](const gaigen::TypeSpec& type) { return type.name == name; });
  if (t == e.types.end()) throw std::logic_error("no type " + name);
  return *t;
}

// Inside a synthetic type, a grade that a spec type holds whole is laid out
// like that type (its order, signs and spellings: pointPair's e3^e1), so that
// a sum of it and another grade copies its coordinates in order; a grade no
// spec type holds whole (the 4-vectors, line's part of grade 3) keeps bitmap
// order.
TEST(ResultTypes, SyntheticTypesLayOutEachGradeLikeTheSpecsTypeOfThatGrade) {
  gaigen::Spec spec = gaigen::parse_spec(kSpec, "result_types.gaspec");
  gaigen::Algebra alg = gaigen::make_algebra(spec);
  gaigen::Expansion e = gaigen::expand(spec, alg);
  const gaigen::TypeSpec& pair = type_of(e, "pointPair");
  const gaigen::TypeSpec& even = type_of(e, "grades_0_2_4");
  ASSERT_EQ(even.slots.size(), 1 + 10 + 5u);
  EXPECT_EQ(even.slots[0].blade, 0u);
  for (size_t i = 0; i < pair.slots.size(); ++i) {
    EXPECT_EQ(even.slots[1 + i].blade, pair.slots[i].blade) << i;
    EXPECT_EQ(even.slots[1 + i].sign, pair.slots[i].sign) << i;
    EXPECT_EQ(even.slots[1 + i].identifier, pair.slots[i].identifier) << i;
  }
  for (size_t i = 12; i < even.slots.size(); ++i) EXPECT_LT(even.slots[i - 1].blade, even.slots[i].blade) << i;
  const gaigen::TypeSpec& odd = type_of(e, "grades_1_3");
  const gaigen::TypeSpec& vector = type_of(e, "vector");
  ASSERT_EQ(odd.slots.size(), 5 + 10u);
  for (size_t i = 0; i < 5; ++i) EXPECT_EQ(odd.slots[i].blade, vector.slots[i].blade) << i;
  for (size_t i = 6; i < odd.slots.size(); ++i) EXPECT_LT(odd.slots[i - 1].blade, odd.slots[i].blade) << i;
}

}  // namespace
