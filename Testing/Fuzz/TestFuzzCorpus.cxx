// Every file of the fuzz corpus (the seeds and the inputs the fuzzer once broke on,
// regression-*.obj) keeps the promises of PrepareSurfaceCheck.h, in every build; so does
// every text the fuzzer's OBJ-token mutation makes of the tetrahedron.
#include "ObjTokenMutator.h"
#include "PrepareSurfaceCheck.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <dirent.h>
#include <iostream>
#include <fstream>
#include <sstream>
#include <vector>

namespace
{
std::vector<std::string> corpusFiles()
{
  std::vector<std::string> names;
  if (DIR* dir = opendir(HT_FUZZ_CORPUS_DIR))
  {
    while (const dirent* entry = readdir(dir))
      if (entry->d_name[0] != '.')
        names.push_back(entry->d_name);
    closedir(dir);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string readText(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
}

TEST(FuzzCorpus, EveryInputKeepsThePromises)
{
  const std::vector<std::string> files = corpusFiles();
  ASSERT_GE(files.size(), 10u) << "corpus missing: " << HT_FUZZ_CORPUS_DIR;
  for (const std::string& name : files)
  {
    std::string outcome;
    EXPECT_EQ(ht::fuzz::checkPrepareSurface(readText(std::string(HT_FUZZ_CORPUS_DIR) + "/" + name),
                &outcome), "")
      << name << " (" << outcome << ")";
    std::cout << name << ": " << outcome << "\n";
  }
}

TEST(FuzzCorpus, SeedsReachEachOutcome)
{
  // The seeds cover a meshed solid, a repaired one and refusals, so the fuzzer starts
  // from every branch.
  std::string outcome;
  EXPECT_EQ(ht::fuzz::checkPrepareSurface(readText(HT_FUZZ_CORPUS_DIR "/cube.obj"), &outcome), "");
  EXPECT_EQ(outcome, "meshed");
  EXPECT_EQ(ht::fuzz::checkPrepareSurface(readText(HT_FUZZ_CORPUS_DIR "/open.obj"), &outcome), "");
  EXPECT_NE(outcome.find("open"), std::string::npos) << outcome;
  EXPECT_EQ(ht::fuzz::checkPrepareSurface(
              readText(HT_FUZZ_CORPUS_DIR "/tetrahedron-slashes-negative.obj"), &outcome), "");
  EXPECT_EQ(outcome, "meshed");
}

TEST(FuzzCorpus, NumberDefectsAreRefusedWithTheirLine)
{
  std::string outcome;
  for (const char* seed : { "tetrahedron-nan.obj", "tetrahedron-overflow.obj", "tetrahedron-zero-index.obj" })
  {
    EXPECT_EQ(ht::fuzz::checkPrepareSurface(readText(std::string(HT_FUZZ_CORPUS_DIR) + "/" + seed), &outcome), "");
    EXPECT_EQ(outcome.rfind("OBJ line ", 0), 0u) << seed << ": " << outcome;
  }
}

TEST(ObjTokenMutator, ReplacesOneNumberReproduciblyAndKeepsThePromises)
{
  const std::string tetrahedron = readText(HT_FUZZ_CORPUS_DIR "/tetrahedron.obj");
  int refused = 0, nonFinite = 0;
  for (unsigned seed = 0; seed < 300; ++seed)
  {
    std::string text = tetrahedron, again = tetrahedron;
    ASSERT_TRUE(ht::fuzz::mutateObjToken(text, seed));
    ASSERT_TRUE(ht::fuzz::mutateObjToken(again, seed));
    EXPECT_EQ(text, again) << "seed " << seed;
    nonFinite += text.find("nan") != std::string::npos || text.find("inf") != std::string::npos ||
      text.find("1e999") != std::string::npos;
    std::string outcome;
    EXPECT_EQ(ht::fuzz::checkPrepareSurface(text, &outcome), "") << text;
    refused += outcome.rfind("OBJ line ", 0) == 0;
  }
  EXPECT_GT(nonFinite, 30);
  EXPECT_GT(refused, 60);
  std::string none = "# no numbers\n";
  EXPECT_FALSE(ht::fuzz::mutateObjToken(none, 1));
}
