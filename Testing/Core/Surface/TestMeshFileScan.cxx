// The checks run on a mesh file before its VTK reader: OBJ (parseObjText), STL, PLY and
// legacy VTK (MeshFileScan.h). Each defect a reader would read silently is refused with
// the line or element and the defect; valid files, including the unusual corners of each
// format, pass.
#include "MeshFileScan.h"
#include "ObjText.h"
#include "SurfaceChecks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace
{
const char* const kTetrahedronVertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
const char* const kTetrahedronFaces = "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";

ht::Status parseObj(const std::string& text, ht::SurfaceMesh* mesh = nullptr)
{
  ht::SurfaceMesh ignored;
  ht::ObjTextReport report;
  return ht::parseObjText(text, mesh ? *mesh : ignored, report);
}

// The tetrahedron with its first vertex's z written as `z`.
std::string objWithZ(const std::string& z)
{
  return "# one\nv 0 0 " + z + "\nv 1 0 0\nv 0 1 0\nv 0 0 1\n" + kTetrahedronFaces;
}

void expectFailure(const ht::Status& status, const std::vector<std::string>& parts)
{
  ASSERT_FALSE(status.ok);
  EXPECT_EQ(status.message.find('\n'), std::string::npos) << status.message;
  for (const std::string& part : parts)
    EXPECT_NE(status.message.find(part), std::string::npos) << "'" << part << "' not in: " << status.message;
}

const double kTetrahedron[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
const int kTetrahedronTriangles[4][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 } };

std::string asciiStl(const std::string& replaceFirstX = "", int dropVertexOfFacet = -1)
{
  std::string text = "solid test\n";
  for (int f = 0; f < 4; ++f)
  {
    text += " facet normal 0 0 0\n  outer loop\n";
    for (int c = 0; c < 3; ++c)
    {
      if (f == dropVertexOfFacet && c == 2)
        continue;
      const double* p = kTetrahedron[kTetrahedronTriangles[f][c]];
      const std::string x = f == 0 && c == 0 && !replaceFirstX.empty() ? replaceFirstX : std::to_string(p[0]);
      text += "   vertex " + x + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
    }
    text += "  endloop\n endfacet\n";
  }
  return text + "endsolid test\n";
}

void putFloat(std::string& bytes, float x, bool bigEndian = false)
{
  uint32_t word;
  std::memcpy(&word, &x, 4);
  for (int i = 0; i < 4; ++i)
    bytes.push_back(char((word >> (8 * (bigEndian ? 3 - i : i))) & 0xff));
}

void putInt(std::string& bytes, int32_t x, bool bigEndian = false)
{
  for (int i = 0; i < 4; ++i)
    bytes.push_back(char((uint32_t(x) >> (8 * (bigEndian ? 3 - i : i))) & 0xff));
}

std::string binaryStl(float firstX = 0.0f, uint32_t announced = 4)
{
  std::string bytes(80, 'b');
  putInt(bytes, int32_t(announced));
  for (int f = 0; f < 4; ++f)
  {
    for (int k = 0; k < 3; ++k)
      putFloat(bytes, 0.0f);
    for (int c = 0; c < 3; ++c)
      for (int d = 0; d < 3; ++d)
        putFloat(bytes, f == 0 && c == 0 && d == 0 ? firstX : float(kTetrahedron[kTetrahedronTriangles[f][c]][d]));
    bytes += std::string(2, '\0');
  }
  return bytes;
}

const char* const kPlyHeader = "ply\nformat ascii 1.0\ncomment a tetrahedron\nelement vertex 4\n"
                               "property float x\nproperty float y\nproperty float z\n"
                               "element face 4\nproperty list uchar int vertex_indices\nend_header\n";

std::string asciiPly(const std::string& firstVertex = "0 0 0", const std::string& firstFace = "3 0 2 1")
{
  return std::string(kPlyHeader) + firstVertex + "\n1 0 0\n0 1 0\n0 0 1\n" + firstFace +
    "\n3 0 1 3\n3 1 2 3\n3 2 0 3\n";
}

std::string binaryPly(bool bigEndian, float firstX = 0.0f, int firstCorner = 0, unsigned char firstCount = 3)
{
  std::string bytes = std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
    " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
  for (int v = 0; v < 4; ++v)
    for (int d = 0; d < 3; ++d)
      putFloat(bytes, v == 0 && d == 0 ? firstX : float(kTetrahedron[v][d]), bigEndian);
  for (int f = 0; f < 4; ++f)
  {
    const unsigned char count = f == 0 ? firstCount : 3;
    bytes.push_back(char(count));
    for (int c = 0; c < count; ++c)
      putInt(bytes, f == 0 && c == 0 ? firstCorner : kTetrahedronTriangles[f][c % 3], bigEndian);
  }
  return bytes;
}
}

TEST(ObjText, ReadsTheTetrahedron)
{
  ht::SurfaceMesh mesh;
  ASSERT_TRUE(parseObj(std::string(kTetrahedronVertices) + kTetrahedronFaces, &mesh));
  EXPECT_EQ(mesh.points.rows(), 4);
  EXPECT_EQ(mesh.triangles.rows(), 4);
  EXPECT_EQ(mesh.triangles(0, 1), 2);
}

TEST(ObjText, RefusesNonFiniteAndNonNumericCoordinates)
{
  for (const char* token : { "nan", "NaN", "-nan", "inf", "-inf", "infinity" })
    expectFailure(parseObj(objWithZ(token)),
      { "OBJ line 2: ", "z coordinate '" + std::string(token) + "' is not a finite number" });
  expectFailure(parseObj(objWithZ("1e999")), { "OBJ line 2: ", "'1e999' overflows a double" });
  expectFailure(parseObj(objWithZ("-1e999")), { "'-1e999' overflows" });
  expectFailure(parseObj(objWithZ("abc")), { "OBJ line 2: ", "'abc' is not a number" });
  expectFailure(parseObj(objWithZ("1.5x")), { "'1.5x' is not a number" });
  expectFailure(parseObj("v 0 0\n"), { "OBJ line 1: ", "three coordinates, this one has 2" });
}

TEST(ObjText, TakesWhatIsANumber)
{
  ht::SurfaceMesh mesh;
  ASSERT_TRUE(parseObj(objWithZ("+1.5e-3"), &mesh));
  EXPECT_DOUBLE_EQ(mesh.points(0, 2), 1.5e-3);
  // An underflow is as close to the value as a double gets.
  ASSERT_TRUE(parseObj(objWithZ("1e-999"), &mesh));
  EXPECT_EQ(mesh.points(0, 2), 0.0);
  ASSERT_TRUE(parseObj(objWithZ("0.5 1.0"), &mesh)); // w is read past
}

TEST(ObjText, RefusesBadFaceIndices)
{
  const std::string v = kTetrahedronVertices;
  expectFailure(parseObj(v + "f 0 2 3\n"), { "OBJ line 5: ", "face corner '0'", "start at 1" });
  expectFailure(parseObj(v + "f 1 2 9\n"), { "OBJ line 5: ", "'9' is out of range: the file has 4 vertices" });
  expectFailure(parseObj(v + "f -1 -2 -5\n"), { "'-5' counts back past the first vertex (4 read so far)" });
  expectFailure(parseObj(v + "f 1 x 3\n"), { "face corner 'x' is not a vertex index" });
  expectFailure(parseObj(v + "f 1 2\n"), { "OBJ line 5: ", "at least three corners, this one has 2" });
  expectFailure(parseObj(v + "f 1 2 # 3\n"), { "this one has 2" });
}

TEST(ObjText, TakesRelativeAndForwardIndices)
{
  ht::SurfaceMesh mesh;
  // Faces before their vertices (vtkOBJReader reads them), and negative indices counting
  // back from the vertices read so far.
  ASSERT_TRUE(parseObj(std::string(kTetrahedronFaces) + kTetrahedronVertices, &mesh));
  EXPECT_EQ(mesh.triangles.rows(), 4);
  ASSERT_TRUE(parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -1 -2\nv 0 0 1\nf -4/1 -3//2 -1/2/3\n", &mesh));
  EXPECT_EQ(mesh.triangles(0, 0), 0);
  EXPECT_EQ(mesh.triangles(0, 1), 2);
  EXPECT_EQ(mesh.triangles(1, 2), 3);
}

TEST(SurfaceChecks, FiniteCoordinatesNameTheFirstPoint)
{
  ht::Points points = ht::Points::Zero(5, 3);
  EXPECT_TRUE(ht::checkFiniteCoordinates(points));
  points(3, 1) = std::numeric_limits<double>::quiet_NaN();
  expectFailure(ht::checkFiniteCoordinates(points), { "point 3 has a NaN or infinite coordinate (y = nan)" });
  points(4, 0) = -std::numeric_limits<double>::infinity();
  expectFailure(ht::checkFiniteCoordinates(points), { "2 points have NaN or infinite coordinates, the first point 3" });
}

TEST(MeshFileScan, AsciiStl)
{
  EXPECT_TRUE(ht::scanStl(asciiStl())) << ht::scanStl(asciiStl()).message;
  expectFailure(ht::scanStl(asciiStl("nan")), { "STL line 4: ", "x coordinate 'nan' is not a finite number" });
  expectFailure(ht::scanStl(asciiStl("inf")), { "STL line 4: ", "is not a finite number" });
  expectFailure(ht::scanStl(asciiStl("1e999")), { "STL line 4: ", "overflows a double" });
  // Finite as a double but not as the float vtkSTLReader stores.
  expectFailure(ht::scanStl(asciiStl("1e39")), { "STL line 4: ", "'1e39' overflows a float" });
  expectFailure(ht::scanStl(asciiStl("abc")), { "STL line 4: ", "'abc' is not a number" });
  expectFailure(ht::scanStl(asciiStl("", 1)), { "STL line 13: ", "a facet has 2 vertices (three needed)" });
  expectFailure(ht::scanStl("this is not a mesh\n"), { "holds no mesh", "19 bytes" });
}

TEST(MeshFileScan, BinaryStl)
{
  EXPECT_TRUE(ht::scanStl(binaryStl()));
  // A binary header may start with "solid": the size decides.
  std::string solid = binaryStl();
  solid.replace(0, 6, "solid ");
  EXPECT_TRUE(ht::scanStl(solid));
  expectFailure(ht::scanStl(binaryStl(std::numeric_limits<float>::quiet_NaN())),
    { "binary STL triangle 0 (counted from 0), corner 1: the x coordinate is nan" });
  expectFailure(ht::scanStl(binaryStl(std::numeric_limits<float>::infinity())), { "triangle 0", "is inf" });
  expectFailure(ht::scanStl(binaryStl(0.0f, 9)), { "announces 9 triangles but the file holds 4" });
}

TEST(MeshFileScan, AsciiPly)
{
  EXPECT_TRUE(ht::scanPly(asciiPly())) << ht::scanPly(asciiPly()).message;
  // Header line 10 is end_header: the first vertex is line 11, the first face line 15.
  expectFailure(ht::scanPly(asciiPly("nan 0 0")), { "PLY line 11: vertex 0", "x 'nan' is not a finite number" });
  expectFailure(ht::scanPly(asciiPly("0 inf 0")), { "PLY line 11: vertex 0", "y 'inf' is not a finite number" });
  expectFailure(ht::scanPly(asciiPly("0 0 1e999")), { "PLY line 11: ", "overflows a double" });
  expectFailure(ht::scanPly(asciiPly("abc 0 0")), { "PLY line 11: ", "'abc' is not a number" });
  expectFailure(ht::scanPly(asciiPly("0 0")), { "PLY line 11: ", "the line ends before" });
  expectFailure(ht::scanPly(asciiPly("0 0 0 7")), { "PLY line 11: ", "more values than the header declares" });
  expectFailure(ht::scanPly(asciiPly("0 0 0", "3 0 2 4")),
    { "PLY line 15: face 0 (counted from 0): ", "corner index 4 is out of range: the file declares 4 vertices" });
  expectFailure(ht::scanPly(asciiPly("0 0 0", "3 0 2 -1")), { "PLY line 15: ", "corner index -1 is out of range" });
  expectFailure(ht::scanPly(asciiPly("0 0 0", "3 0 2 x")), { "PLY line 15: ", "'x' is not an integer" });
  expectFailure(ht::scanPly(asciiPly("0 0 0", "2 0 2")), { "PLY line 15: ", "it has 2 corners (three needed)" });
  std::string cut = asciiPly();
  cut.resize(cut.rfind("3 2 0 3"));
  expectFailure(ht::scanPly(cut), { "the file ends in face 3 of the 4 its header declares" });
  expectFailure(ht::scanPly("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"), { "no end_header" });
}

TEST(MeshFileScan, BinaryPly)
{
  for (const bool big : { false, true })
  {
    EXPECT_TRUE(ht::scanPly(binaryPly(big))) << ht::scanPly(binaryPly(big)).message;
    expectFailure(ht::scanPly(binaryPly(big, std::numeric_limits<float>::quiet_NaN())),
      { "binary PLY vertex 0 (counted from 0): its x coordinate is nan" });
    expectFailure(ht::scanPly(binaryPly(big, 0.0f, 99999)),
      { "binary PLY face 0 (counted from 0): corner index 99999 is out of range" });
    expectFailure(ht::scanPly(binaryPly(big, 0.0f, -1)), { "face 0", "corner index -1 is out of range" });
    expectFailure(ht::scanPly(binaryPly(big, 0.0f, 0, 2)), { "face 0", "it has 2 corners" });
    std::string cut = binaryPly(big);
    cut.resize(cut.size() - 6);
    expectFailure(ht::scanPly(cut), { "binary PLY face 3 (counted from 0): the file ends inside it" });
  }
}

TEST(MeshFileScan, LegacyVtkPoints)
{
  const std::string head = "# vtk DataFile Version 5.1\nvtk output\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n";
  const std::string cells = "POLYGONS 5 12\nOFFSETS vtktypeint64\n0 3 6 9 12\n"
                            "CONNECTIVITY vtktypeint64\n0 2 1 0 1 3 1 2 3 2 0 3\n";
  EXPECT_TRUE(ht::scanLegacyVtk(head + "0 0 0 1 0 0\n0 1 0 0 0 1\n" + cells));
  expectFailure(ht::scanLegacyVtk(head + "0 0 0 1 0 0\n0 nan 0 0 0 1\n" + cells),
    { "VTK line 7: point 2 (counted from 0): its y coordinate 'nan' is not a finite number" });
  expectFailure(ht::scanLegacyVtk(head + "0 0 0 1 0 1e39\n0 1 0 0 0 1\n" + cells), { "VTK line 6: point 1 (counted from 0): its z coordinate '1e39' overflows a float" });
  expectFailure(ht::scanLegacyVtk(head + "0 0 0 1 0 0\n0 1 0 abc 0 1\n" + cells), { "point 3", "'abc' is not a number" });
  // Binary files are left to the reader.
  EXPECT_TRUE(ht::scanLegacyVtk("# vtk DataFile Version 5.1\nvtk output\nBINARY\nDATASET POLYDATA\nPOINTS 1 float\nnan"));
}
