// The registration table: every type once, every schema well-formed.
#include <gtest/gtest.h>

#include <set>

#include "components/registry.hpp"

namespace railcar {
namespace {

TEST(Registry, EveryTypeIsRegisteredOnceWithWellFormedParameters) {
  std::set<std::string> types;
  for (const auto& e : component_registry()) {
    EXPECT_TRUE(types.insert(e.schema->type).second) << e.schema->type;
    EXPECT_FALSE(e.schema->doc.empty()) << e.schema->type;
    std::set<std::string> keys;
    for (const auto& p : e.schema->parameters) {
      EXPECT_TRUE(keys.insert(p.key).second) << e.schema->type << "." << p.key;
      EXPECT_FALSE(p.unit.empty()) << p.key;
      EXPECT_FALSE(p.doc.empty()) << p.key;
      EXPECT_LE(p.min, p.max) << p.key;
      if (p.fallback) {
        EXPECT_TRUE(p.in_range(*p.fallback)) << p.key << " default out of its own range";
      }
    }
  }
  EXPECT_EQ(types.size(), 16u);  // 6 bodies (3 carbodies, bolster, sideframe, wheelset), 9 connectors, 1 constraint
}

TEST(Registry, FindsByNameAndRejectsUnknown) {
  ASSERT_NE(find_component("stucki_damper"), nullptr);
  EXPECT_EQ(find_component("stucki_damper")->connector, ConnectorType::stucki_damper);
  EXPECT_EQ(find_component("stuki_damper"), nullptr);
  EXPECT_EQ(connector_schema(ConnectorType::sidebearer).type, "sidebearer");
}

}  // namespace
}  // namespace railcar
