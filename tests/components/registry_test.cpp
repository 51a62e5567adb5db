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
  EXPECT_EQ(types.size(), component_registry().size());
}

TEST(Registry, EveryConnectorTypeInTheListIsRegisteredWithItsLawsKeys) {
  for (const ConnectorTypeInfo& t : connector_types()) {
    const RegistryEntry* e = find_component(t.name);
    ASSERT_NE(e, nullptr) << t.name;
    EXPECT_EQ(e->connector, t.type) << t.name;
    EXPECT_EQ(e->schema->kind, ComponentKind::connector) << t.name;
    // The law reads its keys in its own order: each is a key of its schema, once.
    std::set<std::string> keys(t.keys.begin(), t.keys.end());
    EXPECT_EQ(keys.size(), t.keys.size()) << t.name;
    EXPECT_EQ(t.keys.size(), e->schema->parameters.size()) << t.name << ": every schema key is read by the law";
    for (const auto& k : t.keys) EXPECT_NE(e->schema->find(k), nullptr) << t.name << "." << k;
    EXPECT_GE(t.stored, static_cast<int>(t.keys.size())) << t.name;
    EXPECT_EQ(static_cast<int>(t.row_names.size()), t.rows) << t.name;
  }
}

TEST(Registry, FindsByNameAndRejectsUnknown) {
  ASSERT_NE(find_component("stucki_damper"), nullptr);
  EXPECT_EQ(find_component("stucki_damper")->connector, ConnectorType::stucki_damper);
  EXPECT_EQ(find_component("stuki_damper"), nullptr);
  EXPECT_EQ(connector_schema(ConnectorType::sidebearer).type, "sidebearer");
}

}  // namespace
}  // namespace railcar
