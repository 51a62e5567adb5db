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

}  // namespace
}  // namespace railcar
