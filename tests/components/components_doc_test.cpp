// docs/components.md is what the schemas generate (regenerate with
// `build/components/railcar_components_doc > docs/components.md`).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "components/schema/components_doc.hpp"

namespace railcar {
namespace {

TEST(ComponentsDoc, DocsFileMatchesTheSchemas) {
  std::ifstream f(RAILCAR_DOCS_DIR "/components.md");
  ASSERT_TRUE(f) << "docs/components.md missing";
  std::stringstream text;
  text << f.rdbuf();
  EXPECT_EQ(text.str(), components_markdown()) << "regenerate docs/components.md with railcar_components_doc";
}

// docs/metrics.md's tables of roles and groups are the laws' declarations:
// the text between its markers is what metric_roles_markdown() makes.
TEST(ComponentsDoc, MetricsPageRoleTablesMatchTheLaws) {
  std::ifstream f(RAILCAR_DOCS_DIR "/metrics.md");
  ASSERT_TRUE(f) << "docs/metrics.md missing";
  std::stringstream text;
  text << f.rdbuf();
  const std::string page = text.str();
  const std::string begin = "<!-- metric roles: generated", end = "<!-- end of metric roles -->";
  const size_t b = page.find(begin), e = page.find(end);
  ASSERT_NE(b, std::string::npos) << "docs/metrics.md lacks its '" << begin << "' marker";
  ASSERT_NE(e, std::string::npos) << "docs/metrics.md lacks its '" << end << "' marker";
  const size_t from = page.find('\n', b) + 1;
  ASSERT_LT(from, e);
  EXPECT_EQ(page.substr(from, e - from), metric_roles_markdown())
      << "regenerate docs/metrics.md's role tables with railcar_components_doc --metric-roles";
}

}  // namespace
}  // namespace railcar
