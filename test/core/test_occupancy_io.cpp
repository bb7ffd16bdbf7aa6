// map_server inputs of occupancy_to_bt (links romeo's map-input library): PGM and PNG reading,
// YAML keys and errors, and the end-to-end extrusion.
#include <gtest/gtest.h>

#include <png.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <octomap/OcTree.h>

#include "map_input.h"
#include "romeo/core/world/occupancy_map.h"

namespace romeo
{
namespace
{
namespace fs = std::filesystem;

class OccupancyIoTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    char tmpl[] = "/tmp/romeo_occupancy_io_XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& bytes) const
  {
    const std::string p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }

  std::string writePng(const std::string& name, int w, int h, bool rgb, const std::vector<std::uint8_t>& px) const
  {
    const std::string p = (dir_ / name).string();
    png_image img;
    std::memset(&img, 0, sizeof(img));
    img.version = PNG_IMAGE_VERSION;
    img.width = w;
    img.height = h;
    img.format = rgb ? PNG_FORMAT_RGB : PNG_FORMAT_GRAY;
    EXPECT_TRUE(png_image_write_to_file(&img, p.c_str(), 0, px.data(), 0, nullptr)) << img.message;
    return p;
  }

  template <class F>
  void expectInputError(F&& f, const std::string& part) const
  {
    try
    {
      f();
      ADD_FAILURE() << "no error, expected one containing: " << part;
    }
    catch (const tools::InputError& e)
    {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  }

  fs::path dir_;
};

TEST_F(OccupancyIoTest, ReadsBinaryAndAsciiPgm)
{
  GreyImage a = tools::loadGreyImage(write("a.pgm", std::string("P5\n# comment\n3 2\n255\n") + std::string("\x00\x80\xff\x01\x02\x03", 6)));
  EXPECT_EQ(a.width, 3);
  EXPECT_EQ(a.height, 2);
  EXPECT_EQ(a.pixels, (std::vector<std::uint8_t>{ 0, 128, 255, 1, 2, 3 }));
  GreyImage b = tools::loadGreyImage(write("b.pgm", "P2\n2 2\n15\n0 15\n# mid\n5 10\n"));
  EXPECT_EQ(b.pixels, (std::vector<std::uint8_t>{ 0, 255, 85, 170 }));
  GreyImage c = tools::loadGreyImage(write("c.pgm", std::string("P5 1 1 65535\n") + "\xff\xff"));
  EXPECT_EQ(c.pixels, (std::vector<std::uint8_t>{ 255 }));
}

TEST_F(OccupancyIoTest, BadPgmIsRejected)
{
  expectInputError([&] { tools::loadGreyImage(write("t.pgm", "P5\n4 4\n255\n\x01\x02")); }, "truncated pixel data");
  expectInputError([&] { tools::loadGreyImage(write("h.pgm", "P5\n4\n")); }, "bad PGM file");
  expectInputError([&] { tools::loadGreyImage(write("x.png", "this is not an image")); },
                   "not a PGM (P2/P5) or PNG image");
  expectInputError([&] { tools::loadGreyImage((dir_ / "none.pgm").string()); }, "cannot open image");
}

TEST_F(OccupancyIoTest, ReadsGreyAndColourPng)
{
  const GreyImage g = tools::loadGreyImage(writePng("g.png", 2, 2, false, { 0, 50, 205, 255 }));
  EXPECT_EQ(g.width, 2);
  EXPECT_EQ(g.pixels, (std::vector<std::uint8_t>{ 0, 50, 205, 255 }));
  // Colour is averaged like map_server does: (30 + 60 + 90) / 3 = 60.
  const GreyImage c = tools::loadGreyImage(writePng("c.png", 1, 1, true, { 30, 60, 90 }));
  EXPECT_EQ(c.pixels, (std::vector<std::uint8_t>{ 60 }));
  std::string broken = "\x89PNG\r\n\x1a\n garbage";
  expectInputError([&] { tools::loadGreyImage(write("broken.png", broken)); }, "bad PNG file");
}

TEST_F(OccupancyIoTest, ReadsMapServerYamlWithRelativeImage)
{
  fs::create_directory(dir_ / "maps");
  write("maps/room.pgm", std::string("P5\n2 1\n255\n") + std::string("\x00\xff", 2));
  const std::string yaml =
      write("maps/room.yaml", "image: room.pgm\nresolution: 0.05\norigin: [-1.0, 2.0, 0.0]\n"
                              "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\nextra_key: ignored\n");
  const tools::OccupancyMapInput in = tools::loadOccupancyMapYaml(yaml);
  EXPECT_EQ(in.image_path, (dir_ / "maps" / "room.pgm").string());
  EXPECT_EQ(in.image.width, 2);
  EXPECT_DOUBLE_EQ(in.config.resolution, 0.05);
  EXPECT_EQ(in.config.origin, Eigen::Vector3d(-1.0, 2.0, 0.0));
  EXPECT_FALSE(in.config.negate);
  const auto tree = extrudeOccupancyMap(in.image, in.config);
  const octomap::OcTreeNode* n = tree->search(-0.975, 2.025, 0.5);
  ASSERT_NE(n, nullptr);
  EXPECT_TRUE(tree->isNodeOccupied(n));
  EXPECT_EQ(tree->search(-0.925, 2.025, 0.5), nullptr);
}

TEST_F(OccupancyIoTest, MapYamlErrorsNameTheKeyOrFile)
{
  write("m.pgm", std::string("P5\n1 1\n255\n") + std::string(1, '\0'));
  const std::string good = "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\n"
                           "free_thresh: 0.196\nnegate: 0\n";
  auto load = [&](const std::string& text) { tools::loadOccupancyMapYaml(write("m.yaml", text)); };
  EXPECT_NO_THROW(load(good));
  expectInputError([&] { load("image: m.pgm\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.1\nnegate: 0\n"); },
                   "m.yaml: missing key 'resolution'");
  expectInputError([&] { load(good + "mode: raw\n"); }, "mode: 'raw' is not supported");
  expectInputError([&] { load("image: none.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\n"
                              "free_thresh: 0.196\nnegate: 0\n"); },
                   "none.pgm: cannot open image");
  expectInputError([&] { load("image: m.pgm\nresolution: 0.05\norigin: [0, 0]\noccupied_thresh: 0.65\n"
                              "free_thresh: 0.196\nnegate: 0\n"); },
                   "origin: expected a list of 3 numbers");
  expectInputError([&] { load("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\n"
                              "free_thresh: 0.196\nnegate: maybe\n"); },
                   "negate: expected true/false or 0/1");
}

}  // namespace
}  // namespace romeo
