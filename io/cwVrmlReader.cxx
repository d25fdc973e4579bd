// VRML 2.0 (VRML97, .wrl) reader: every Shape becomes a part in world coordinates, named by
// its DEF name or by its nearest DEF'd grouping node, grouped under its DEF'd grouping nodes.
//
// Hand-written because vtkVRMLImporter fills a vtkRenderer (io/ links no rendering module),
// flattens names away and reports no line numbers. A tokenizer and a recursive-descent parser
// build a small scene graph (DEF/USE shared as pointers); a traversal composes the full VRML
// Transform (T C R SR S -SR -C) and emits IndexedFaceSet and Box geometry. Unknown nodes,
// PROTO/EXTERNPROTO declarations and ROUTEs are skipped structurally. Nesting depth, USE
// expansion and instanced points are bounded, so garbage or a truncated file ends in an
// InputError with a line number, never a crash or a hang.
#include "cwFormatReaders.h"

#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <set>
#include <string_view>

namespace cw
{
namespace
{

constexpr int kMaxDepth = 256;              // node nesting, in the file and through USE
constexpr long long kMaxVisits = 1LL << 20; // node instances a traversal may visit
constexpr long long kMaxShapes = 1LL << 18; // Shape instances (parts)
constexpr long long kMaxPoints = 1LL << 25; // instanced points in all parts

enum class TokKind
{
  End,
  Word,
  String,
  LBrace,
  RBrace,
  LBracket,
  RBracket
};

struct Token
{
  TokKind Kind = TokKind::End;
  std::string_view Text;
  size_t Line = 0;
};

std::string Quote(std::string_view tok)
{
  std::string s(tok.substr(0, 40));
  for (char& c : s)
  {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e)
    {
      c = '?';
    }
  }
  return "'" + s + (tok.size() > 40 ? "...'" : "'");
}

/// An integer-valued double as text, without casting values beyond the range of integers.
std::string Integer(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.0f", v);
  return buf;
}

std::string LineText(size_t line)
{
  return "line " + std::to_string(line) + ": ";
}

/// VRML's lexical rules: '#' comments, commas are whitespace, strings with \" and \\ escapes.
class Lexer
{
public:
  Lexer(std::string_view text, size_t pos, const std::string& path)
    : Text(text)
    , Pos(pos)
    , Path(path)
  {
  }

  Token Next()
  {
    this->SkipSpace();
    Token t;
    t.Line = this->Line;
    if (this->Pos >= this->Text.size())
    {
      return t;
    }
    const char c = this->Text[this->Pos];
    switch (c)
    {
      case '{':
        t.Kind = TokKind::LBrace;
        break;
      case '}':
        t.Kind = TokKind::RBrace;
        break;
      case '[':
        t.Kind = TokKind::LBracket;
        break;
      case ']':
        t.Kind = TokKind::RBracket;
        break;
      case '"':
        return this->String();
      default:
        return this->Word();
    }
    t.Text = this->Text.substr(this->Pos, 1);
    ++this->Pos;
    return t;
  }

  Token Peek()
  {
    const size_t pos = this->Pos;
    const size_t line = this->Line;
    Token t = this->Next();
    this->Pos = pos;
    this->Line = line;
    return t;
  }

  /// Steps back to just before t, a token this lexer returned.
  void Rewind(const Token& t)
  {
    this->Pos = static_cast<size_t>(t.Text.data() - this->Text.data());
    this->Line = t.Line;
  }

  size_t Line = 1;

private:
  static bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == ','; }

  static bool Ends(char c)
  {
    return IsSpace(c) || c == '\n' || c == '#' || c == '"' || c == '{' || c == '}' || c == '[' ||
      c == ']' || static_cast<unsigned char>(c) < 0x20;
  }

  [[noreturn]] void Binary(char c) const
  {
    char hex[8];
    std::snprintf(hex, sizeof(hex), "0x%02x", static_cast<unsigned char>(c));
    throw InputError(this->Path, "",
      LineText(this->Line) + "binary data (byte " + hex + "), not a VRML text file");
  }

  void SkipSpace()
  {
    while (this->Pos < this->Text.size())
    {
      const char c = this->Text[this->Pos];
      if (c == '\n')
      {
        ++this->Line;
        ++this->Pos;
      }
      else if (IsSpace(c))
      {
        ++this->Pos;
      }
      else if (c == '#')
      {
        while (this->Pos < this->Text.size() && this->Text[this->Pos] != '\n')
        {
          ++this->Pos;
        }
      }
      else if (static_cast<unsigned char>(c) < 0x20)
      {
        this->Binary(c);
      }
      else
      {
        return;
      }
    }
  }

  Token String()
  {
    Token t;
    t.Kind = TokKind::String;
    t.Line = this->Line;
    const size_t start = ++this->Pos;
    while (this->Pos < this->Text.size())
    {
      const char c = this->Text[this->Pos];
      if (c == '\\' && this->Pos + 1 < this->Text.size())
      {
        this->Pos += 2;
        continue;
      }
      if (c == '"')
      {
        t.Text = this->Text.substr(start, this->Pos - start);
        ++this->Pos;
        return t;
      }
      if (c == '\n')
      {
        ++this->Line;
      }
      else if (c == '\0')
      {
        this->Binary(c);
      }
      ++this->Pos;
    }
    throw InputError(
      this->Path, "", LineText(t.Line) + "string not closed before the end of the file");
  }

  Token Word()
  {
    Token t;
    t.Kind = TokKind::Word;
    t.Line = this->Line;
    const size_t start = this->Pos;
    while (this->Pos < this->Text.size() && !Ends(this->Text[this->Pos]))
    {
      ++this->Pos;
    }
    t.Text = this->Text.substr(start, this->Pos - start);
    return t;
  }

  std::string_view Text;
  size_t Pos;
  const std::string& Path;
};

struct Node;
using NodePtr = std::shared_ptr<Node>;

/// A field as written: its numbers (TRUE = 1, FALSE = 0), nodes and strings, untyped; the
/// traversal checks the fields it uses.
struct Field
{
  std::string Name;
  size_t Line = 0;
  std::vector<double> Numbers;
  std::vector<NodePtr> Nodes; // a NULL node is a nullptr entry
  size_t NumStrings = 0;
};

struct Node
{
  std::string Type;
  std::string Def;
  size_t Line = 0;
  std::vector<Field> Fields;

  const Field* Find(std::string_view name) const
  {
    for (const auto& f : this->Fields)
    {
      if (f.Name == name)
      {
        return &f;
      }
    }
    return nullptr;
  }
};

bool IsNumberStart(char c)
{
  return (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
}

bool IsValue(const Token& t)
{
  return t.Kind == TokKind::Word &&
    (IsNumberStart(t.Text.front()) || t.Text == "TRUE" || t.Text == "FALSE");
}

class Parser
{
public:
  Parser(std::string_view text, size_t start, const std::string& path, Diagnostics& diag)
    : Lex(text, start, path)
    , Path(path)
    , Diag(diag)
  {
  }

  std::vector<NodePtr> ParseScene()
  {
    std::vector<NodePtr> roots;
    for (;;)
    {
      Token t = this->Lex.Next();
      if (t.Kind == TokKind::End)
      {
        return roots;
      }
      if (t.Kind != TokKind::Word)
      {
        this->Fail(t.Line, "expected a node, found " + Quote(t.Text));
      }
      if (this->Statement(t))
      {
        continue;
      }
      if (NodePtr n = this->ParseNode(t, 1))
      {
        roots.push_back(n);
      }
    }
  }

  std::set<std::string> Protos;

private:
  [[noreturn]] void Fail(size_t line, const std::string& problem) const
  {
    throw InputError(this->Path, "", LineText(line) + problem);
  }

  Token ExpectWord(const std::string& what)
  {
    Token t = this->Lex.Next();
    if (t.Kind != TokKind::Word)
    {
      this->Fail(t.Line,
        "expected " + what + ", found " +
          (t.Kind == TokKind::End ? std::string("the end of the file") : Quote(t.Text)));
    }
    return t;
  }

  /// PROTO, EXTERNPROTO and ROUTE, at the top or inside a node body: skipped (PROTO bodies
  /// are their own name space, so nothing in them is visible outside).
  bool Statement(const Token& t)
  {
    if (t.Text == "ROUTE")
    {
      this->ExpectWord("the source of a ROUTE");
      Token to = this->ExpectWord("TO");
      if (to.Text != "TO")
      {
        this->Fail(to.Line, "expected TO in a ROUTE, found " + Quote(to.Text));
      }
      this->ExpectWord("the destination of a ROUTE");
      return true;
    }
    if (t.Text == "PROTO" || t.Text == "EXTERNPROTO")
    {
      Token name = this->ExpectWord("a PROTO name");
      this->Protos.insert(std::string(name.Text));
      this->SkipBalanced(TokKind::LBracket, t);
      if (t.Text == "PROTO")
      {
        this->SkipBalanced(TokKind::LBrace, t);
      }
      else
      {
        Token url = this->Lex.Peek();
        if (url.Kind == TokKind::String)
        {
          this->Lex.Next();
        }
        else
        {
          this->SkipBalanced(TokKind::LBracket, t);
        }
      }
      if (!this->WarnedProto)
      {
        this->WarnedProto = true;
        this->Diag.Warn(this->Path, "",
          LineText(t.Line) + "PROTO declarations are not expanded; their instances are skipped");
      }
      return true;
    }
    return false;
  }

  /// Skips a bracketed block (its tokens, so strings and comments are respected).
  void SkipBalanced(TokKind open, const Token& statement)
  {
    Token t = this->Lex.Next();
    if (t.Kind != open)
    {
      this->Fail(t.Line,
        std::string("expected '") + (open == TokKind::LBrace ? "{" : "[") + "' in " +
          std::string(statement.Text) + ", found " + Quote(t.Text));
    }
    long long depth = 1;
    while (depth > 0)
    {
      t = this->Lex.Next();
      switch (t.Kind)
      {
        case TokKind::End:
          this->Fail(t.Line,
            "unexpected end of the file in the " + std::string(statement.Text) +
              " started at line " + std::to_string(statement.Line));
        case TokKind::LBrace:
        case TokKind::LBracket:
          ++depth;
          break;
        case TokKind::RBrace:
        case TokKind::RBracket:
          --depth;
          break;
        default:
          break;
      }
    }
  }

  double Number(const Token& t) const
  {
    if (t.Text == "TRUE")
    {
      return 1.0;
    }
    if (t.Text == "FALSE")
    {
      return 0.0;
    }
    std::string_view s = t.Text;
    const bool negative = !s.empty() && s.front() == '-';
    if (!s.empty() && (s.front() == '+' || s.front() == '-'))
    {
      s.remove_prefix(1);
    }
    double value = 0.0;
    bool ok = false;
    if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X'))
    {
      unsigned long long v = 0;
      auto res = std::from_chars(s.data() + 2, s.data() + s.size(), v, 16);
      ok = res.ec == std::errc() && res.ptr == s.data() + s.size();
      value = static_cast<double>(v);
    }
    else if (!s.empty() && s.front() != '+' && s.front() != '-')
    {
      auto res = std::from_chars(s.data(), s.data() + s.size(), value);
      ok = (res.ec == std::errc() || res.ec == std::errc::result_out_of_range) &&
        res.ptr == s.data() + s.size();
      if (res.ec == std::errc::result_out_of_range)
      {
        value = std::strtod(std::string(s).c_str(), nullptr);
      }
    }
    if (!ok)
    {
      this->Fail(t.Line, "malformed number " + Quote(t.Text));
    }
    return negative ? -value : value;
  }

  /// A node statement starting with first: DEF name Type { }, USE name, NULL or Type { }.
  NodePtr ParseNode(const Token& first, int depth)
  {
    if (first.Text == "NULL")
    {
      return nullptr;
    }
    if (first.Text == "USE")
    {
      Token name = this->ExpectWord("a name after USE");
      auto it = this->Defs.find(std::string(name.Text));
      if (it == this->Defs.end())
      {
        this->Fail(name.Line, "USE " + Quote(name.Text) + " of a name not DEF'd before");
      }
      return it->second;
    }
    if (first.Text == "DEF")
    {
      Token name = this->ExpectWord("a name after DEF");
      Token type = this->ExpectWord("a node type after DEF " + std::string(name.Text));
      if (type.Text == "USE" || type.Text == "DEF" || type.Text == "NULL")
      {
        this->Fail(
          type.Line, "DEF " + Quote(name.Text) + " must name a node, not " + Quote(type.Text));
      }
      NodePtr node = this->ParseBody(type, depth);
      node->Def = std::string(name.Text);
      // Bound after the body, so a node can never contain itself: the graph stays acyclic.
      this->Defs[node->Def] = node;
      return node;
    }
    return this->ParseBody(first, depth);
  }

  NodePtr ParseBody(const Token& type, int depth)
  {
    if (depth > kMaxDepth)
    {
      this->Fail(type.Line, "nodes nested deeper than " + std::to_string(kMaxDepth) + " levels");
    }
    if (IsValue(type))
    {
      this->Fail(type.Line, "expected a node type, found " + Quote(type.Text));
    }
    Token open = this->Lex.Next();
    if (open.Kind != TokKind::LBrace)
    {
      this->Fail(open.Line,
        "expected '{' after the node type " + Quote(type.Text) + ", found " +
          (open.Kind == TokKind::End ? std::string("the end of the file") : Quote(open.Text)));
    }
    auto node = std::make_shared<Node>();
    node->Type = std::string(type.Text);
    node->Line = type.Line;
    for (;;)
    {
      Token t = this->Lex.Next();
      if (t.Kind == TokKind::RBrace)
      {
        return node;
      }
      if (t.Kind == TokKind::End)
      {
        this->Fail(t.Line,
          "unexpected end of the file: " + node->Type + " opened at line " +
            std::to_string(node->Line) + " is not closed");
      }
      if (t.Kind != TokKind::Word || IsValue(t))
      {
        this->Fail(t.Line, "expected a field name in " + node->Type + ", found " + Quote(t.Text));
      }
      if (this->Statement(t))
      {
        continue;
      }
      Token next = this->Lex.Peek();
      if (next.Kind == TokKind::Word && next.Text == "IS")
      {
        this->Lex.Next();
        this->ExpectWord("a PROTO field name after IS");
        continue;
      }
      Field field;
      field.Name = std::string(t.Text);
      field.Line = t.Line;
      this->ParseValue(field, node->Type, depth);
      node->Fields.push_back(std::move(field));
    }
  }

  /// True (and the node parsed into field) when t starts a node: DEF, USE, NULL or a type
  /// followed by '{'.
  bool TryNode(const Token& t, Field& field, int depth)
  {
    if (t.Text == "DEF" || t.Text == "USE" || t.Text == "NULL")
    {
      field.Nodes.push_back(this->ParseNode(t, depth + 1));
      return true;
    }
    if (this->Lex.Peek().Kind == TokKind::LBrace)
    {
      field.Nodes.push_back(this->ParseNode(t, depth + 1));
      return true;
    }
    return false;
  }

  /// A field value of any type: a [list], a node, one string, or a run of numbers and
  /// booleans. Nothing (the next token is a field name or '}') is an empty value.
  void ParseValue(Field& field, const std::string& nodeType, int depth)
  {
    Token t = this->Lex.Peek();
    if (t.Kind == TokKind::LBracket)
    {
      this->Lex.Next();
      for (;;)
      {
        t = this->Lex.Next();
        if (t.Kind == TokKind::RBracket)
        {
          return;
        }
        if (t.Kind == TokKind::Word)
        {
          if (IsValue(t))
          {
            field.Numbers.push_back(this->Number(t));
            continue;
          }
          if (this->TryNode(t, field, depth))
          {
            continue;
          }
        }
        else if (t.Kind == TokKind::String)
        {
          ++field.NumStrings;
          continue;
        }
        else if (t.Kind == TokKind::End)
        {
          this->Fail(t.Line,
            "unexpected end of the file in the list of " + nodeType + "." + field.Name +
              " started at line " + std::to_string(field.Line));
        }
        this->Fail(t.Line,
          "unexpected " + Quote(t.Text) + " in the list of " + nodeType + "." + field.Name +
            " (line " + std::to_string(field.Line) + ")");
      }
    }
    if (t.Kind == TokKind::String)
    {
      this->Lex.Next();
      ++field.NumStrings;
      return;
    }
    if (t.Kind == TokKind::Word)
    {
      if (IsValue(t))
      {
        while (IsValue(t))
        {
          this->Lex.Next();
          field.Numbers.push_back(this->Number(t));
          t = this->Lex.Peek();
        }
        return;
      }
      this->Lex.Next();
      if (this->TryNode(t, field, depth))
      {
        return;
      }
      // Not a node: the word is the next field name. Step back so the body reads it.
      this->Lex.Rewind(t);
      return;
    }
    if (t.Kind == TokKind::LBrace)
    {
      this->Fail(t.Line, "unexpected '{' after " + nodeType + "." + field.Name);
    }
    // '}' or ']' or the end: an empty value; the body reports what is wrong.
  }

  Lexer Lex;
  const std::string& Path;
  Diagnostics& Diag;
  std::map<std::string, NodePtr> Defs;
  bool WarnedProto = false;
};

/// 4x4 affine transform acting on column vectors: p' = M p.
struct Mat4
{
  double M[4][4] = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 } };

  Mat4 operator*(const Mat4& b) const
  {
    Mat4 r;
    for (int i = 0; i < 4; ++i)
    {
      for (int j = 0; j < 4; ++j)
      {
        double s = 0.0;
        for (int k = 0; k < 4; ++k)
        {
          s += this->M[i][k] * b.M[k][j];
        }
        r.M[i][j] = s;
      }
    }
    return r;
  }

  static Mat4 Translation(double x, double y, double z)
  {
    Mat4 r;
    r.M[0][3] = x;
    r.M[1][3] = y;
    r.M[2][3] = z;
    return r;
  }

  static Mat4 Scale(double x, double y, double z)
  {
    Mat4 r;
    r.M[0][0] = x;
    r.M[1][1] = y;
    r.M[2][2] = z;
    return r;
  }

  /// Rotation by angle (radians) about axis; a zero axis is no rotation.
  static Mat4 Rotation(double ax, double ay, double az, double angle)
  {
    Mat4 r;
    const double len = std::sqrt(ax * ax + ay * ay + az * az);
    if (len == 0.0 || angle == 0.0)
    {
      return r;
    }
    const double x = ax / len, y = ay / len, z = az / len;
    const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
    r.M[0][0] = t * x * x + c;
    r.M[0][1] = t * x * y - s * z;
    r.M[0][2] = t * x * z + s * y;
    r.M[1][0] = t * x * y + s * z;
    r.M[1][1] = t * y * y + c;
    r.M[1][2] = t * y * z - s * x;
    r.M[2][0] = t * x * z - s * y;
    r.M[2][1] = t * y * z + s * x;
    r.M[2][2] = t * z * z + c;
    return r;
  }

  double Determinant3() const
  {
    const auto& m = this->M;
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
      m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
      m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  }

  void Apply(const double p[3], double out[3]) const
  {
    for (int i = 0; i < 3; ++i)
    {
      out[i] = this->M[i][0] * p[0] + this->M[i][1] * p[1] + this->M[i][2] * p[2] + this->M[i][3];
    }
  }
};

/// Walks the scene graph, emitting one RawPart per Shape instance.
class SceneBuilder
{
public:
  SceneBuilder(const std::string& path, Diagnostics& diag, const std::set<std::string>& protos)
    : Path(path)
    , Diag(diag)
    , Protos(protos)
  {
  }

  void Visit(const Node* node, const Mat4& world, const std::string& nearest, int depth)
  {
    if (!node)
    {
      return;
    }
    if (depth > kMaxDepth)
    {
      this->Fail(node->Line,
        "the scene graph is deeper than " + std::to_string(kMaxDepth) + " levels (through USE)");
    }
    if (++this->Visits > kMaxVisits)
    {
      this->Fail(node->Line,
        "USE expands the scene to more than " + std::to_string(kMaxVisits) + " node instances");
    }
    const std::string& type = node->Type;
    if (type == "Shape")
    {
      this->EmitShape(*node, world, node->Def.empty() ? nearest : node->Def);
      return;
    }
    const bool grouping = type == "Transform" || type == "Group" || type == "Anchor" ||
      type == "Collision" || type == "Billboard" || type == "Switch" || type == "LOD";
    if (!grouping)
    {
      this->Skip(*node);
      return;
    }

    Mat4 m = world;
    if (type == "Transform")
    {
      m = world * this->LocalTransform(*node);
    }
    // Which children: all of them, Switch's chosen one, LOD's most detailed level. (A
    // Billboard's rotation depends on the viewer; its children are placed as a Group's.)
    std::vector<const Node*> children;
    auto addAll = [&](const Field* f)
    {
      if (f)
      {
        for (const auto& c : f->Nodes)
        {
          children.push_back(c.get());
        }
      }
    };
    if (type == "Switch")
    {
      const Field* choice = node->Find("choice");
      if (!choice)
      {
        choice = node->Find("children");
      }
      const Field* which = node->Find("whichChoice");
      double w = -1.0;
      if (which)
      {
        if (which->Numbers.size() != 1)
        {
          this->Fail(which->Line, "Switch.whichChoice needs one integer");
        }
        w = which->Numbers[0];
      }
      if (choice && w >= 0 && w < static_cast<double>(choice->Nodes.size()))
      {
        children.push_back(choice->Nodes[static_cast<size_t>(w)].get());
      }
    }
    else if (type == "LOD")
    {
      const Field* level = node->Find("level");
      if (!level)
      {
        level = node->Find("children");
      }
      if (level && !level->Nodes.empty())
      {
        children.push_back(level->Nodes[0].get());
      }
    }
    else
    {
      addAll(node->Find("children"));
    }

    if (!node->Def.empty())
    {
      this->Groups.push_back(node->Def);
    }
    for (const Node* c : children)
    {
      this->Visit(c, m, node->Def.empty() ? nearest : node->Def, depth + 1);
    }
    if (!node->Def.empty())
    {
      this->Groups.pop_back();
    }
  }

  std::vector<RawPart> Parts;

private:
  [[noreturn]] void Fail(size_t line, const std::string& problem) const
  {
    throw InputError(this->Path, "", LineText(line) + problem);
  }

  void Skip(const Node& node)
  {
    static const std::set<std::string> harmless = { "Viewpoint", "NavigationInfo", "WorldInfo",
      "Background", "Fog", "DirectionalLight", "PointLight", "SpotLight", "Sound", "AudioClip",
      "TimeSensor", "TouchSensor", "ProximitySensor", "VisibilitySensor", "CylinderSensor",
      "PlaneSensor", "SphereSensor", "Script", "ColorInterpolator", "CoordinateInterpolator",
      "NormalInterpolator", "OrientationInterpolator", "PositionInterpolator",
      "ScalarInterpolator" };
    if (harmless.count(node.Type) || !this->Warned.insert(node.Type).second)
    {
      return;
    }
    if (node.Type == "Inline")
    {
      this->Diag.Warn(this->Path, "",
        LineText(node.Line) + "Inline is not supported (read the inlined file itself), skipped");
    }
    else if (this->Protos.count(node.Type))
    {
      this->Diag.Warn(this->Path, "",
        LineText(node.Line) + "instance of PROTO '" + node.Type + "' not expanded, skipped");
    }
    else
    {
      this->Diag.Warn(this->Path, "",
        LineText(node.Line) + "node type '" + node.Type + "' is not supported, skipped");
    }
  }

  /// The numbers of field name of node, n of them (or def when the field is absent).
  std::array<double, 4> Vec(
    const Node& node, const char* name, size_t n, std::array<double, 4> def) const
  {
    const Field* f = node.Find(name);
    if (!f)
    {
      return def;
    }
    if (f->Numbers.size() != n || !f->Nodes.empty() || f->NumStrings)
    {
      this->Fail(f->Line,
        node.Type + "." + name + " needs " + std::to_string(n) + " numbers, found " +
          std::to_string(f->Numbers.size()));
    }
    std::array<double, 4> v{};
    for (size_t k = 0; k < n; ++k)
    {
      if (!std::isfinite(f->Numbers[k]))
      {
        this->Fail(f->Line, node.Type + "." + name + " is not finite");
      }
      v[k] = f->Numbers[k];
    }
    return v;
  }

  /// VRML97 6.52: P' = T C R SR S -SR -C P.
  Mat4 LocalTransform(const Node& node) const
  {
    const auto t = this->Vec(node, "translation", 3, { 0, 0, 0, 0 });
    const auto r = this->Vec(node, "rotation", 4, { 0, 0, 1, 0 });
    const auto s = this->Vec(node, "scale", 3, { 1, 1, 1, 0 });
    const auto so = this->Vec(node, "scaleOrientation", 4, { 0, 0, 1, 0 });
    const auto c = this->Vec(node, "center", 3, { 0, 0, 0, 0 });
    return Mat4::Translation(t[0], t[1], t[2]) * Mat4::Translation(c[0], c[1], c[2]) *
      Mat4::Rotation(r[0], r[1], r[2], r[3]) * Mat4::Rotation(so[0], so[1], so[2], so[3]) *
      Mat4::Scale(s[0], s[1], s[2]) * Mat4::Rotation(so[0], so[1], so[2], -so[3]) *
      Mat4::Translation(-c[0], -c[1], -c[2]);
  }

  /// The single node of field name, or nullptr. A node of another type than expected (a
  /// PROTO instance, say) is skipped with a warning.
  const Node* Child(const Node& node, const char* name, const char* expected = nullptr)
  {
    const Field* f = node.Find(name);
    if (!f || f->Nodes.empty())
    {
      if (f && (!f->Numbers.empty() || f->NumStrings))
      {
        this->Fail(f->Line, node.Type + "." + name + " must be a node");
      }
      return nullptr;
    }
    if (f->Nodes.size() != 1)
    {
      this->Fail(f->Line, node.Type + "." + name + " must be a single node");
    }
    const Node* c = f->Nodes[0].get();
    if (c && expected && c->Type != expected)
    {
      if (this->Warned.insert(node.Type + "." + name + " " + c->Type).second)
      {
        this->Diag.Warn(this->Path, "",
          LineText(f->Line) + node.Type + "." + name + " is a " + c->Type + ", not a " + expected +
            "; skipped");
      }
      return nullptr;
    }
    return c;
  }

  void EmitShape(const Node& shape, const Mat4& world, const std::string& name)
  {
    if (++this->Shapes > kMaxShapes)
    {
      this->Fail(shape.Line, "more than " + std::to_string(kMaxShapes) + " Shape instances");
    }
    RawPart part;
    part.Name = name;
    part.Groups = this->Groups;
    if (const Node* appearance = this->Child(shape, "appearance", "Appearance"))
    {
      if (const Node* material = this->Child(*appearance, "material", "Material"))
      {
        const auto d = this->Vec(*material, "diffuseColor", 3, { 0.8, 0.8, 0.8, 0 });
        part.HasColor = true;
        for (int k = 0; k < 3; ++k)
        {
          part.Color[k] = std::min(1.0, std::max(0.0, d[k]));
        }
      }
    }
    const Node* geometry = this->Child(shape, "geometry");
    if (!geometry)
    {
      return;
    }
    std::vector<double> points;
    std::vector<vtkIdType> offsets{ 0 };
    std::vector<vtkIdType> conn;
    bool ccw = true;
    if (geometry->Type == "IndexedFaceSet")
    {
      this->IndexedFaceSet(*geometry, points, offsets, conn, ccw);
    }
    else if (geometry->Type == "Box")
    {
      Box(this->Vec(*geometry, "size", 3, { 2, 2, 2, 0 }), points, offsets, conn);
    }
    else
    {
      if (this->Warned.insert("geometry " + geometry->Type).second)
      {
        this->Diag.Warn(this->Path, name,
          LineText(geometry->Line) + "geometry " + geometry->Type + " is not supported, skipped");
      }
      return;
    }

    const size_t numPoints = points.size() / 3;
    this->Points += static_cast<long long>(numPoints);
    if (this->Points > kMaxPoints)
    {
      this->Fail(
        shape.Line, "USE expands the scene to more than " + std::to_string(kMaxPoints) + " points");
    }
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    pts->SetNumberOfPoints(static_cast<vtkIdType>(numPoints));
    for (size_t i = 0; i < numPoints; ++i)
    {
      double p[3];
      world.Apply(&points[3 * i], p);
      pts->SetPoint(static_cast<vtkIdType>(i), p);
    }
    // A mirroring transform turns counter-clockwise faces clockwise: flip them back so that
    // outward normals stay outward.
    if (ccw != (world.Determinant3() >= 0.0))
    {
      for (size_t c = 0; c + 1 < offsets.size(); ++c)
      {
        std::reverse(conn.begin() + offsets[c], conn.begin() + offsets[c + 1]);
      }
    }
    vtkNew<vtkIdTypeArray> offsetArray;
    offsetArray->SetNumberOfValues(static_cast<vtkIdType>(offsets.size()));
    std::copy(offsets.begin(), offsets.end(), offsetArray->GetPointer(0));
    vtkNew<vtkIdTypeArray> connArray;
    connArray->SetNumberOfValues(static_cast<vtkIdType>(conn.size()));
    std::copy(conn.begin(), conn.end(), connArray->GetPointer(0));
    vtkNew<vtkCellArray> polys;
    polys->SetData(offsetArray, connArray);
    part.Mesh = vtkSmartPointer<vtkPolyData>::New();
    part.Mesh->SetPoints(pts);
    part.Mesh->SetPolys(polys);
    this->Parts.push_back(std::move(part));
  }

  void IndexedFaceSet(const Node& ifs, std::vector<double>& points, std::vector<vtkIdType>& offsets,
    std::vector<vtkIdType>& conn, bool& ccw)
  {
    const Node* coord = this->Child(ifs, "coord", "Coordinate");
    if (coord)
    {
      if (const Field* p = coord->Find("point"))
      {
        if (p->Numbers.size() % 3 != 0 || !p->Nodes.empty() || p->NumStrings)
        {
          this->Fail(p->Line,
            "Coordinate.point needs x y z triples, found " + std::to_string(p->Numbers.size()) +
              " numbers");
        }
        for (double v : p->Numbers)
        {
          if (!std::isfinite(v))
          {
            this->Fail(p->Line, "Coordinate.point has a non-finite coordinate");
          }
        }
        points = p->Numbers;
      }
    }
    const auto numPoints = static_cast<double>(points.size() / 3);
    if (const Field* ccwField = ifs.Find("ccw"))
    {
      if (ccwField->Numbers.size() != 1)
      {
        this->Fail(ccwField->Line, "IndexedFaceSet.ccw needs TRUE or FALSE");
      }
      ccw = ccwField->Numbers[0] != 0.0;
    }
    const Field* index = ifs.Find("coordIndex");
    if (!index)
    {
      return;
    }
    if (!index->Nodes.empty() || index->NumStrings)
    {
      this->Fail(index->Line, "IndexedFaceSet.coordIndex must hold integers");
    }
    size_t k = 0;
    for (double v : index->Numbers)
    {
      if (v != std::floor(v) || v < -1.0 || v >= numPoints)
      {
        std::string what = v != std::floor(v) || !std::isfinite(v) ? "is not an integer"
                                                                   : "refers to point " +
            Integer(v) + " but the Coordinate has " + Integer(numPoints) + " points";
        this->Fail(
          index->Line, "IndexedFaceSet.coordIndex entry " + std::to_string(k) + " " + what);
      }
      if (v == -1.0)
      {
        if (conn.size() > static_cast<size_t>(offsets.back()))
        {
          offsets.push_back(static_cast<vtkIdType>(conn.size()));
        }
      }
      else
      {
        conn.push_back(static_cast<vtkIdType>(v));
      }
      ++k;
    }
    if (conn.size() > static_cast<size_t>(offsets.back()))
    {
      offsets.push_back(static_cast<vtkIdType>(conn.size())); // the last face may omit -1
    }
  }

  static void Box(const std::array<double, 4>& size, std::vector<double>& points,
    std::vector<vtkIdType>& offsets, std::vector<vtkIdType>& conn)
  {
    const double h[3] = { size[0] / 2, size[1] / 2, size[2] / 2 };
    for (int i = 0; i < 8; ++i)
    {
      points.push_back(i & 1 ? h[0] : -h[0]);
      points.push_back(i & 2 ? h[1] : -h[1]);
      points.push_back(i & 4 ? h[2] : -h[2]);
    }
    // Counter-clockwise seen from outside.
    const vtkIdType quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
      { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
    for (const auto& q : quads)
    {
      conn.insert(conn.end(), q, q + 4);
      offsets.push_back(static_cast<vtkIdType>(conn.size()));
    }
  }

  const std::string& Path;
  Diagnostics& Diag;
  const std::set<std::string>& Protos;
  std::vector<std::string> Groups;
  std::set<std::string> Warned;
  long long Visits = 0;
  long long Shapes = 0;
  long long Points = 0;
};

} // namespace

std::vector<RawPart> ReadVrmlParts(const std::string& path, Diagnostics& diag)
{
  const std::string bytes = ReadFileBytes(path);
  std::string_view text(bytes);
  if (text.size() >= 2 && static_cast<unsigned char>(text[0]) == 0x1f &&
    static_cast<unsigned char>(text[1]) == 0x8b)
  {
    throw InputError(path, "", "gzip-compressed VRML; decompress it (gunzip) first");
  }
  size_t start = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF")
  {
    start = 3; // UTF-8 byte order mark
  }
  std::string_view header = text.substr(start, text.find('\n', start) - start);
  if (header.substr(0, 10) == "#VRML V1.0")
  {
    throw InputError(path, "", "VRML 1.0 is not supported, convert to 2.0");
  }
  if (header.substr(0, 10) != "#VRML V2.0")
  {
    throw InputError(path, "",
      header.substr(0, 4) == "#X3D"
        ? "X3D is not supported; export VRML 2.0 ('#VRML V2.0 utf8')"
        : "not a VRML 2.0 file: the first line must be '#VRML V2.0 utf8'");
  }
  // The header is a comment: the lexer skips it and counts its line.
  Parser parser(text, start, path, diag);
  const std::vector<NodePtr> roots = parser.ParseScene();
  SceneBuilder builder(path, diag, parser.Protos);
  for (const auto& root : roots)
  {
    builder.Visit(root.get(), Mat4(), std::string(), 1);
  }
  return std::move(builder.Parts);
}

} // namespace cw
