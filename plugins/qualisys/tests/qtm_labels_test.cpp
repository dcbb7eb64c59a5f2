// The 3D-parameters label reader: order, entities, whitespace, and bounded rejection.
#include <gtest/gtest.h>

#include "qtm_labels.hpp"

namespace softafford::qualisys {
namespace {

const char* kXml =
    "<QTM_Parameters_Ver_1.28><The_3D><AxisUpwards>+Z</AxisUpwards>"
    "<CalibrationTime>2026-01-01</CalibrationTime><Labels>3</Labels>"
    "<Label><Name>M1</Name><RGBColor>255</RGBColor><Trajectory_Type>Measured</Trajectory_Type>"
    "</Label><Label>\n <Name> tip &amp; base </Name></Label><Label><Name>&lt;x&gt;</Name></Label>"
    "<Bones><Bone From=\"M1\" To=\"M2\" Color=\"1\"/></Bones></The_3D></QTM_Parameters_Ver_1.28>";

TEST(QtmLabels, ReadsLabelsInOrderWithEntities) {
  std::string error;
  const auto labels = parse3DLabels(kXml, error);
  ASSERT_TRUE(labels) << error;
  ASSERT_EQ(labels->size(), 3u);
  EXPECT_EQ((*labels)[0], "M1");
  EXPECT_EQ((*labels)[1], "tip & base");
  EXPECT_EQ((*labels)[2], "<x>");
}

TEST(QtmLabels, RejectsBrokenDocuments) {
  const std::pair<std::string, std::string> cases[] = {
      {"", "no <The_3D>"},
      {"<The_3D><Labels>2</Labels><Label><Name>a</Name></Label></The_3D>", "says 2 but 1"},
      {"<The_3D><Labels>x</Labels></The_3D>", "not a count"},
      {"<The_3D><Label><RGBColor>1</RGBColor></Label></The_3D>", "has no <Name>"},
      {"<The_3D><Label><Name>a&bogus;</Name></Label></The_3D>", "unknown entity"},
      {"<The_3D><Label><Name>" + std::string(300, 'a') + "</Name></Label></The_3D>",
       "longer than 256"},
      {"<The_3D><Label><Name>a</Name></Label>", "no <The_3D>"},  // truncated
  };
  for (const auto& [xml, expect] : cases) {
    std::string error;
    EXPECT_FALSE(parse3DLabels(xml, error)) << xml;
    EXPECT_NE(error.find(expect), std::string::npos) << xml << " -> " << error;
  }
}

TEST(QtmLabels, TheLabelCountIsBounded) {
  std::string xml = "<The_3D>";
  for (int i = 0; i < 11; ++i) xml += "<Label><Name>m" + std::to_string(i) + "</Name></Label>";
  xml += "</The_3D>";
  std::string error;
  EXPECT_TRUE(parse3DLabels(xml, error, 11));
  EXPECT_FALSE(parse3DLabels(xml, error, 10));
  EXPECT_NE(error.find("more than 10 labels"), std::string::npos) << error;
}

}  // namespace
}  // namespace softafford::qualisys
