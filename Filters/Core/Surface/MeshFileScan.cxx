#include "MeshFileScan.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace ht
{
namespace
{
bool isSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' || c == '\n';
}
}

std::string_view nextToken(std::string_view line, size_t& pos)
{
  while (pos < line.size() && isSpace(line[pos]))
    ++pos;
  const size_t start = pos;
  while (pos < line.size() && !isSpace(line[pos]))
    ++pos;
  return line.substr(start, pos - start);
}

namespace
{


std::string lowered(std::string_view text)
{
  std::string s(text);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

// Calls visit(line, number) for each line of [begin, end) of the text, numbered from
// firstNumber, until visit returns false. Returns the offset where it stopped.
template <typename Visit>
size_t forEachLine(std::string_view all, size_t begin, long long firstNumber, Visit visit)
{
  long long number = firstNumber;
  for (size_t start = begin; start < all.size();)
  {
    size_t stop = all.find('\n', start);
    if (stop == std::string_view::npos)
      stop = all.size();
    if (!visit(all.substr(start, stop - start), number++))
      return start;
    start = stop + 1;
  }
  return all.size();
}

std::string axisName(int d)
{
  return std::string(1, "xyz"[d]);
}

// parseFiniteNumber, and within float range for formats whose readers store floats.
std::string parseFloatCoordinate(std::string_view token, double& value)
{
  std::string defect = parseFiniteNumber(token, value);
  if (defect.empty() && std::abs(value) > double(std::numeric_limits<float>::max()))
    defect = "'" + std::string(token) + "' overflows a float (the reader stores floats)";
  return defect;
}

uint32_t littleEndian32(const unsigned char* p)
{
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

std::string formatNumber(double x)
{
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

Status scanAsciiStl(const std::string& bytes)
{
  Status status;
  bool inLoop = false;
  int loopVertices = 0;
  forEachLine(bytes, 0, 1, [&](std::string_view line, long long number) {
    const auto fail = [&](const std::string& why) {
      status = Status::failure("STL line " + std::to_string(number) + ": " + why);
      return false;
    };
    size_t pos = 0;
    const std::string keyword = lowered(nextToken(line, pos));
    if (keyword == "outer")
    {
      inLoop = true;
      loopVertices = 0;
    }
    else if (keyword == "endloop")
    {
      if (loopVertices < 3)
        return fail("a facet has " + std::to_string(loopVertices) + " vertices (three needed)");
      inLoop = false;
    }
    else if (keyword == "vertex")
    {
      for (int d = 0; d < 3; ++d)
      {
        const std::string_view token = nextToken(line, pos);
        if (token.empty())
          return fail("a vertex needs three coordinates, this one has " + std::to_string(d));
        double x = 0;
        const std::string defect = parseFloatCoordinate(token, x);
        if (!defect.empty())
          return fail("the vertex's " + axisName(d) + " coordinate " + defect);
      }
      loopVertices += inLoop;
    }
    return true;
  });
  return status;
}

Status scanBinaryStl(const std::string& bytes)
{
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const uint64_t triangles = littleEndian32(data + 80);
  const uint64_t room = (bytes.size() - 84) / 50;
  if (room < triangles)
    return Status::failure("binary STL: the header announces " + std::to_string(triangles) +
      " triangles but the file holds " + std::to_string(room) + " (truncated?)");
  for (uint64_t t = 0; t < triangles; ++t)
    for (int k = 0; k < 9; ++k)
    {
      const uint32_t word = littleEndian32(data + 84 + 50 * t + 12 + 4 * uint64_t(k));
      float x;
      std::memcpy(&x, &word, sizeof x);
      if (!std::isfinite(x))
        return Status::failure("binary STL triangle " + std::to_string(t) + " (counted from 0), corner " +
          std::to_string(k / 3 + 1) + ": the " + axisName(k % 3) + " coordinate is " +
          formatNumber(double(x)));
    }
  return Status::success();
}

// PLY's scalar types.
enum class PlyType
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64,
  Unknown
};

PlyType plyType(std::string_view name)
{
  if (name == "char" || name == "int8")
    return PlyType::Int8;
  if (name == "uchar" || name == "uint8")
    return PlyType::UInt8;
  if (name == "short" || name == "int16")
    return PlyType::Int16;
  if (name == "ushort" || name == "uint16")
    return PlyType::UInt16;
  if (name == "int" || name == "int32")
    return PlyType::Int32;
  if (name == "uint" || name == "uint32")
    return PlyType::UInt32;
  if (name == "float" || name == "float32")
    return PlyType::Float32;
  if (name == "double" || name == "float64")
    return PlyType::Float64;
  return PlyType::Unknown;
}

size_t plySize(PlyType type)
{
  switch (type)
  {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
    default:
      return 0;
  }
}

bool isFloat(PlyType type)
{
  return type == PlyType::Float32 || type == PlyType::Float64;
}

struct PlyProperty
{
  std::string name;
  PlyType type = PlyType::Unknown;      // of the value, or of a list's items
  PlyType countType = PlyType::Unknown; // of a list's count; Unknown for a scalar
  bool isList() const { return countType != PlyType::Unknown; }
};

struct PlyElement
{
  std::string name;
  unsigned long long count = 0;
  std::vector<PlyProperty> properties;
};

// What the scan checks in each value: the vertices' coordinates and the faces' corners.
enum class PlyRole
{
  Other,
  Coordinate,
  Corners
};

PlyRole roleOf(const PlyElement& element, const PlyProperty& property)
{
  if (element.name == "vertex" && !property.isList() &&
    (property.name == "x" || property.name == "y" || property.name == "z"))
    return PlyRole::Coordinate;
  if (element.name == "face" && property.isList() &&
    (property.name == "vertex_indices" || property.name == "vertex_index"))
    return PlyRole::Corners;
  return PlyRole::Other;
}

// A binary value of the given type at p, as a double (exact for every PLY type).
double readBinary(const unsigned char* p, PlyType type, bool bigEndian)
{
  unsigned char b[8];
  const size_t n = plySize(type);
  for (size_t i = 0; i < n; ++i)
    b[i] = bigEndian ? p[n - 1 - i] : p[i];
  switch (type)
  {
    case PlyType::Int8:
      return double(int8_t(b[0]));
    case PlyType::UInt8:
      return double(b[0]);
    case PlyType::Int16:
    {
      int16_t v;
      std::memcpy(&v, b, 2);
      return v;
    }
    case PlyType::UInt16:
    {
      uint16_t v;
      std::memcpy(&v, b, 2);
      return v;
    }
    case PlyType::Int32:
    {
      int32_t v;
      std::memcpy(&v, b, 4);
      return v;
    }
    case PlyType::UInt32:
    {
      uint32_t v;
      std::memcpy(&v, b, 4);
      return v;
    }
    case PlyType::Float32:
    {
      float v;
      std::memcpy(&v, b, 4);
      return double(v);
    }
    case PlyType::Float64:
    {
      double v;
      std::memcpy(&v, b, 8);
      return v;
    }
    default:
      return 0;
  }
}

// An ASCII value of the given type: "" or the defect.
std::string parseAsciiValue(std::string_view token, PlyType type, PlyRole role, double& value)
{
  if (isFloat(type))
  {
    if (role == PlyRole::Coordinate)
      return type == PlyType::Float32 ? parseFloatCoordinate(token, value) : parseFiniteNumber(token, value);
    std::string defect = parseFiniteNumber(token, value);
    // A NaN normal or colour is the exporter's business; only a non-number is refused.
    return defect.find("is not a number") != std::string::npos ? defect : "";
  }
  long long integer = 0;
  const char* end = token.data() + token.size();
  const auto [ptr, error] = std::from_chars(token.data(), end, integer);
  if (token.empty() || error != std::errc() || ptr != end)
    return "'" + std::string(token) + "' is not an integer";
  value = double(integer);
  return "";
}

// Checks one value in its role; "" or the defect.
std::string checkValue(PlyRole role, const PlyProperty& property, double value,
  unsigned long long vertices)
{
  if (role == PlyRole::Coordinate && !std::isfinite(value))
    return "its " + property.name + " coordinate is " + formatNumber(value);
  if (role == PlyRole::Corners && !(value >= 0 && value < double(vertices)))
    return "corner index " + formatNumber(value) + " is out of range: the file declares " +
      std::to_string(vertices) + " vertices";
  return "";
}

std::string corners(double count)
{
  return "it has " + formatNumber(count) + " corners (three needed)";
}
}

std::string parseFiniteNumber(std::string_view token, double& value)
{
  const std::string quoted = "'" + std::string(token) + "'";
  std::string_view digits = token;
  if (!digits.empty() && digits.front() == '+') // from_chars takes no leading '+'
    digits.remove_prefix(1);
  const char* end = digits.data() + digits.size();
  const auto [ptr, error] = std::from_chars(digits.data(), end, value);
  if (digits.empty() || ptr != end ||
    (error != std::errc() && error != std::errc::result_out_of_range))
    return quoted + " is not a number";
  if (error == std::errc::result_out_of_range)
  {
    // from_chars leaves value unset: tell an underflow from an overflow by the exponent.
    const size_t e = digits.find_first_of("eE");
    if (e != std::string_view::npos && e + 1 < digits.size() && digits[e + 1] == '-')
    {
      value = 0.0;
      return "";
    }
    return quoted + " overflows a double";
  }
  // from_chars reads "nan", "inf" and "infinity" as numbers.
  if (!std::isfinite(value))
    return quoted + " is not a finite number";
  return "";
}

Status scanStl(const std::string& bytes)
{
  if (bytes.size() >= 84 &&
    bytes.size() == 84 + 50 * uint64_t(littleEndian32(reinterpret_cast<const unsigned char*>(bytes.data()) + 80)))
    return scanBinaryStl(bytes);
  // A binary header may start with "solid" too: bytes no text has tell them apart, as
  // vtkSTLReader tells them (vtksys' DetectFileType looks at the first 256 bytes).
  const size_t head = std::min<size_t>(bytes.size(), 256);
  size_t binaryBytes = 0;
  for (size_t i = 0; i < head; ++i)
  {
    const unsigned char c = (unsigned char)bytes[i];
    binaryBytes += c == 0 || c > 126 || (c < 32 && !isSpace(char(c)));
  }
  size_t pos = 0;
  if (lowered(nextToken(bytes, pos)) == "solid" && binaryBytes == 0)
    return scanAsciiStl(bytes);
  if (bytes.size() < 84)
    return Status::failure("holds no mesh: not an ASCII STL (no 'solid' line) and too short (" +
      std::to_string(bytes.size()) + " bytes) for a binary one");
  return scanBinaryStl(bytes);
}

Status scanPly(const std::string& bytes)
{
  std::vector<PlyElement> elements;
  std::string format;
  bool ended = false;
  Status status;
  const size_t body = forEachLine(bytes, 0, 1, [&](std::string_view line, long long number) {
    const auto fail = [&](const std::string& why) {
      status = Status::failure("PLY header line " + std::to_string(number) + ": " + why);
      return false;
    };
    size_t pos = 0;
    const std::string_view keyword = nextToken(line, pos);
    if (number == 1)
      return keyword == "ply" ? true : fail("the file does not start with 'ply'");
    if (keyword == "end_header")
    {
      ended = true;
      return false;
    }
    if (keyword == "format")
      format = std::string(nextToken(line, pos));
    else if (keyword == "element")
    {
      PlyElement element;
      element.name = std::string(nextToken(line, pos));
      const std::string_view count = nextToken(line, pos);
      const auto [ptr, error] = std::from_chars(count.data(), count.data() + count.size(), element.count);
      if (element.name.empty() || count.empty() || error != std::errc() || ptr != count.data() + count.size())
        return fail("'" + std::string(line) + "' is not 'element NAME COUNT'");
      elements.push_back(element);
    }
    else if (keyword == "property")
    {
      if (elements.empty())
        return fail("a property before any element");
      PlyProperty property;
      std::string_view type = nextToken(line, pos);
      if (type == "list")
      {
        property.countType = plyType(nextToken(line, pos));
        type = nextToken(line, pos);
        if (property.countType == PlyType::Unknown || isFloat(property.countType))
          return fail("a list property needs an integer count type");
      }
      property.type = plyType(type);
      property.name = std::string(nextToken(line, pos));
      if (property.type == PlyType::Unknown || property.name.empty())
        return fail("'" + std::string(line) + "' is not 'property TYPE NAME'");
      elements.back().properties.push_back(property);
    }
    return true;
  });
  if (!status)
    return status;
  if (!ended)
    return Status::failure("PLY: the header has no end_header line");
  const size_t headerLines = size_t(std::count(bytes.begin(), bytes.begin() + long(body), '\n')) + 1;
  const size_t dataStart = std::min(bytes.size(), bytes.find('\n', body) == std::string::npos
      ? bytes.size() : bytes.find('\n', body) + 1);
  unsigned long long vertices = 0;
  for (const PlyElement& element : elements)
    if (element.name == "vertex")
      vertices = element.count;

  if (format == "ascii")
  {
    size_t element = 0;
    unsigned long long record = 0;
    const auto skipEmpty = [&] {
      while (element < elements.size() && record == elements[element].count)
        ++element, record = 0;
    };
    skipEmpty();
    forEachLine(bytes, dataStart, (long long)headerLines + 1, [&](std::string_view line, long long number) {
      size_t pos = 0;
      if (nextToken(line, pos).empty())
        return true;
      pos = 0;
      if (element == elements.size())
        return true; // vtkPLYReader stops reading here as well
      const PlyElement& e = elements[element];
      const auto fail = [&](const std::string& why) {
        status = Status::failure("PLY line " + std::to_string(number) + ": " + e.name + " " +
          std::to_string(record) + " (counted from 0): " + why);
        return false;
      };
      for (const PlyProperty& property : e.properties)
      {
        const PlyRole role = roleOf(e, property);
        double count = 1;
        if (property.isList())
        {
          const std::string_view token = nextToken(line, pos);
          if (token.empty())
            return fail("the line ends before its " + property.name + " list");
          const std::string defect = parseAsciiValue(token, property.countType, PlyRole::Other, count);
          if (!defect.empty())
            return fail("the count of " + property.name + ": " + defect);
          if (role == PlyRole::Corners && count < 3)
            return fail(corners(count));
        }
        for (long long k = 0; k < (long long)count; ++k)
        {
          const std::string_view token = nextToken(line, pos);
          if (token.empty())
            return fail("the line ends before its " + property.name + " values");
          double value = 0;
          std::string defect = parseAsciiValue(token, property.type, role, value);
          if (!defect.empty())
            return fail(property.name + " " + defect);
          defect = checkValue(role, property, value, vertices);
          if (!defect.empty())
            return fail(defect);
        }
      }
      if (!nextToken(line, pos).empty())
        return fail("the line has more values than the header declares");
      ++record;
      skipEmpty();
      return true;
    });
    if (status && element < elements.size())
      return Status::failure("PLY: the file ends in " + elements[element].name + " " +
        std::to_string(record) + " of the " + std::to_string(elements[element].count) +
        " its header declares");
    return status;
  }
  if (format != "binary_little_endian" && format != "binary_big_endian")
    return Status::failure("PLY: unknown format '" + format + "'");
  const bool bigEndian = format == "binary_big_endian";
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  size_t at = dataStart;
  for (const PlyElement& e : elements)
    for (unsigned long long record = 0; record < e.count; ++record)
    {
      const auto fail = [&](const std::string& why) {
        return Status::failure("binary PLY " + e.name + " " + std::to_string(record) +
          " (counted from 0): " + why);
      };
      const auto truncated = [&] {
        return fail("the file ends inside it (the header declares " + std::to_string(e.count) + ")");
      };
      for (const PlyProperty& property : e.properties)
      {
        const PlyRole role = roleOf(e, property);
        double count = 1;
        if (property.isList())
        {
          if (bytes.size() - at < plySize(property.countType))
            return truncated();
          count = readBinary(data + at, property.countType, bigEndian);
          at += plySize(property.countType);
          if (role == PlyRole::Corners && count < 3)
            return fail(corners(count));
          if (count < 0)
            return fail("its " + property.name + " list has a negative count");
        }
        const size_t size = plySize(property.type);
        if (double(bytes.size() - at) < count * double(size))
          return truncated();
        for (long long k = 0; k < (long long)count; ++k, at += size)
        {
          const std::string defect =
            checkValue(role, property, readBinary(data + at, property.type, bigEndian), vertices);
          if (!defect.empty())
            return fail(defect);
        }
      }
    }
  return Status::success();
}

Status scanLegacyVtk(const std::string& bytes)
{
  bool ascii = false;
  unsigned long long expected = 0, seen = 0;
  bool inPoints = false, floatPoints = false;
  Status status;
  forEachLine(bytes, 0, 1, [&](std::string_view line, long long number) {
    size_t pos = 0;
    const std::string keyword = lowered(nextToken(line, pos));
    if (number == 3)
    {
      ascii = keyword == "ascii";
      return ascii;
    }
    if (!inPoints)
    {
      if (ascii && keyword == "points")
      {
        const std::string_view count = nextToken(line, pos);
        const auto [ptr, error] = std::from_chars(count.data(), count.data() + count.size(), expected);
        if (error != std::errc() || ptr != count.data() + count.size())
        {
          status = Status::failure("VTK line " + std::to_string(number) + ": '" + std::string(line) +
            "' is not 'POINTS COUNT TYPE'");
          return false;
        }
        expected *= 3;
        floatPoints = lowered(nextToken(line, pos)) == "float";
        inPoints = expected > 0;
      }
      return true;
    }
    pos = 0;
    for (std::string_view token = nextToken(line, pos); !token.empty() && seen < expected;
         token = nextToken(line, pos), ++seen)
    {
      double x = 0;
      const std::string defect = floatPoints ? parseFloatCoordinate(token, x) : parseFiniteNumber(token, x);
      if (!defect.empty())
      {
        status = Status::failure("VTK line " + std::to_string(number) + ": point " +
          std::to_string(seen / 3) + " (counted from 0): its " + axisName(int(seen % 3)) +
          " coordinate " + defect);
        return false;
      }
    }
    return seen < expected;
  });
  return status;
}
}
