#include "xml_reader.hpp"

#include "quoted_char.hpp"

#include <cctype>
#include <cstdint>
#include <map>
#include <optional>

namespace mp::exporting {

namespace {

constexpr int max_nesting = 256;
// Entity values cannot hold references, so an expansion is at most a value per reference; this
// caps the sum over the file (a 64 MiB file of references to a long value would otherwise grow
// to many GB).
constexpr std::size_t max_expanded_bytes = std::size_t{16} << 20;

std::string where(XmlPosition p) {
    return "line " + std::to_string(p.line) + ", column " + std::to_string(p.column);
}

class Reader {
public:
    Reader(std::string_view text, std::string_view file) : m_text(text), m_file(file) {}

    Expected<XmlElement> document() {
        if (auto e = skip_misc(true)) return *e;
        if (at_end() || peek() != '<') return fail("expected the root element '<svg ...>'");
        XmlElement root;
        if (auto e = element(root, 0)) return *e;
        if (auto e = skip_misc(false)) return *e;
        if (!at_end())
            return fail("unexpected content after the root element </" + root.name + ">");
        return root;
    }

private:
    std::string_view m_text;
    std::string m_file;
    std::size_t m_at = 0;
    XmlPosition m_pos;
    std::map<std::string, std::string, std::less<>> m_entities; // declared in the DOCTYPE
    std::size_t m_expanded = 0; // bytes written by entity expansion so far

    bool at_end() const { return m_at >= m_text.size(); }
    char peek(std::size_t ahead = 0) const {
        return m_at + ahead < m_text.size() ? m_text[m_at + ahead] : '\0';
    }
    bool starts(std::string_view s) const { return m_text.substr(m_at, s.size()) == s; }
    void advance(std::size_t n = 1) {
        for (std::size_t i = 0; i < n && !at_end(); ++i) {
            if (m_text[m_at] == '\n') {
                ++m_pos.line;
                m_pos.column = 1;
            } else {
                ++m_pos.column;
            }
            ++m_at;
        }
    }
    void skip_space() {
        while (!at_end() && std::isspace(static_cast<unsigned char>(peek())))
            advance();
    }
    Error fail(const std::string& message) const { return fail_at(m_pos, message); }
    Error fail_at(XmlPosition p, const std::string& message) const {
        return Error{m_file, where(p), message};
    }
    std::string found() const {
        if (at_end()) return "the end of the file";
        return quoted(peek());
    }

    // Skips until `end` (inclusive); error when the file ends first.
    std::optional<Error> skip_past(std::string_view end, std::string_view what) {
        const XmlPosition start = m_pos;
        while (!at_end() && !starts(end))
            advance();
        if (at_end())
            return fail_at(start, std::string(what) + std::string(" is not closed by '") +
                                      std::string(end) + "'");
        advance(end.size());
        return {};
    }

    // Comments, processing instructions, the DOCTYPE (prolog only) and white space.
    std::optional<Error> skip_misc(bool prolog) {
        for (;;) {
            skip_space();
            if (starts("<?")) {
                if (auto e = skip_past("?>", "a processing instruction '<?'")) return e;
            } else if (starts("<!--")) {
                if (auto e = skip_past("-->", "a comment '<!--'")) return e;
            } else if (prolog && starts("<!DOCTYPE")) {
                if (auto e = doctype()) return e;
            } else {
                return {};
            }
        }
    }

    // A quoted literal ("..." or '...') at the cursor, returned without its quotes.
    std::optional<Error> literal(std::string_view what, std::string_view& out) {
        const char quote = peek();
        if (quote != '"' && quote != '\'')
            return fail("expected a quoted " + std::string(what) + ", found " + found());
        const XmlPosition start = m_pos;
        advance();
        const std::size_t first = m_at;
        while (!at_end() && peek() != quote)
            advance();
        if (at_end())
            return fail_at(start,
                           "the " + std::string(what) + " is not closed by " + quoted(quote));
        out = m_text.substr(first, m_at - first);
        advance();
        return {};
    }

    // Advances to the first character of `stops` outside quotes (or the end): quoted literals,
    // called `what` in errors, are skipped whole, so a '>' inside one does not stop it.
    std::optional<Error> skip_to_unquoted(std::string_view stops, std::string_view what) {
        while (!at_end() && stops.find(peek()) == std::string_view::npos) {
            if (peek() == '"' || peek() == '\'') {
                std::string_view ignored;
                if (auto e = literal(what, ignored)) return e;
            } else {
                advance();
            }
        }
        return {};
    }

    // Skips a markup declaration (<!ELEMENT, <!ATTLIST, <!NOTATION) to its '>', quotes included.
    std::optional<Error> skip_declaration() {
        const XmlPosition start = m_pos;
        if (auto e = skip_to_unquoted(">", "literal")) return e;
        if (at_end()) return fail_at(start, "a declaration '<!' is not closed by '>'");
        advance();
        return {};
    }

    // <!ENTITY name "value">: an internal general entity whose value is plain text is kept for
    // expansion in attribute values. Anything that could reach outside the file or grow without
    // bound is refused: external entities (SYSTEM / PUBLIC), parameter entities (%), and values
    // holding references or markup ('&', '%', '<'), so an expansion is never expanded again.
    std::optional<Error> entity_declaration() {
        const XmlPosition start = m_pos;
        advance(8); // "<!ENTITY"
        skip_space();
        if (peek() == '%')
            return fail_at(start, "parameter entities (<!ENTITY % ...>) are not supported");
        const std::string entity = name();
        if (entity.empty()) return fail("expected an entity name after <!ENTITY, found " + found());
        skip_space();
        if (starts("SYSTEM") || starts("PUBLIC"))
            return fail_at(start, "entity '" + entity +
                                      "' is external (SYSTEM or PUBLIC); SVG import never reads "
                                      "other files: replace its references with their text");
        std::string_view value;
        if (auto e = literal("value of entity '" + entity + "'", value)) return e;
        if (value.find_first_of("&%<") != std::string_view::npos)
            return fail_at(start, "entity '" + entity +
                                      "' holds a reference or markup ('&', '%' or '<'); only "
                                      "plain-text entities are expanded");
        skip_space();
        if (peek() != '>')
            return fail("expected '>' to close <!ENTITY " + entity + ", found " + found());
        advance();
        m_entities.emplace(entity, std::string(value)); // the first declaration binds (XML 4.2)
        return {};
    }

    // <!DOCTYPE name [external id] [internal subset]>: the external DTD is never read; the
    // internal subset's plain-text entities are kept, its other declarations skipped.
    std::optional<Error> doctype() {
        const XmlPosition start = m_pos;
        advance(9); // "<!DOCTYPE"
        if (auto e = skip_to_unquoted("[>", "DOCTYPE identifier")) return e;
        if (at_end()) return fail_at(start, "<!DOCTYPE is not closed by '>'");
        if (peek() == '[') {
            advance();
            for (;;) {
                skip_space();
                if (at_end())
                    return fail_at(start, "the internal subset of <!DOCTYPE is not closed by ']'");
                if (peek() == ']') {
                    advance();
                    break;
                }
                if (starts("<!--")) {
                    if (auto e = skip_past("-->", "a comment '<!--'")) return e;
                } else if (starts("<?")) {
                    if (auto e = skip_past("?>", "a processing instruction '<?'")) return e;
                } else if (starts("<!ENTITY")) {
                    if (auto e = entity_declaration()) return e;
                } else if (starts("<!")) {
                    if (auto e = skip_declaration()) return e;
                } else if (peek() == '%') {
                    return fail("parameter entity references are not supported in <!DOCTYPE");
                } else {
                    return fail("expected a declaration or ']' in <!DOCTYPE, found " + found());
                }
            }
            skip_space();
        }
        if (peek() != '>') return fail("expected '>' to close <!DOCTYPE, found " + found());
        advance();
        return {};
    }

    static bool name_char(char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '-' ||
               c == '.' || static_cast<unsigned char>(c) >= 0x80;
    }

    std::string name() {
        const std::size_t start = m_at;
        while (!at_end() && name_char(peek()))
            advance();
        return std::string(m_text.substr(start, m_at - start));
    }

    // Replaces entities in raw attribute text.
    std::optional<Error> decode(std::string_view raw, XmlPosition start, std::string& out) {
        out.clear();
        for (std::size_t i = 0; i < raw.size(); ++i) {
            if (raw[i] == '<')
                return fail_at(start, "'<' is not allowed in an attribute value (write &lt;)");
            if (raw[i] != '&') {
                out += raw[i];
                continue;
            }
            const std::size_t semi = raw.find(';', i);
            if (semi == std::string_view::npos)
                return fail_at(start, "'&' without ';' in an attribute value (write &amp;)");
            const std::string_view entity = raw.substr(i + 1, semi - i - 1);
            if (entity == "amp")
                out += '&';
            else if (entity == "lt")
                out += '<';
            else if (entity == "gt")
                out += '>';
            else if (entity == "quot")
                out += '"';
            else if (entity == "apos")
                out += '\'';
            else if (entity.size() > 1 && entity[0] == '#') {
                const bool hex = entity[1] == 'x' || entity[1] == 'X';
                std::uint32_t code = 0;
                const std::string_view digits = entity.substr(hex ? 2 : 1);
                bool ok = !digits.empty();
                for (char c : digits) {
                    const int v = std::isdigit(static_cast<unsigned char>(c)) ? c - '0'
                                  : hex && std::isxdigit(static_cast<unsigned char>(c))
                                      ? std::tolower(static_cast<unsigned char>(c)) - 'a' + 10
                                      : -1;
                    if (v < 0 || code > 0x10FFFF)
                        ok = false;
                    else
                        code = code * (hex ? 16 : 10) + static_cast<std::uint32_t>(v);
                }
                if (!ok || code > 0x10FFFF)
                    return fail_at(start,
                                   "bad character reference '&" + std::string(entity) + ";'");
                // UTF-8.
                if (code < 0x80)
                    out += static_cast<char>(code);
                else if (code < 0x800) {
                    out += static_cast<char>(0xC0 | (code >> 6));
                    out += static_cast<char>(0x80 | (code & 0x3F));
                } else if (code < 0x10000) {
                    out += static_cast<char>(0xE0 | (code >> 12));
                    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
                    out += static_cast<char>(0x80 | (code & 0x3F));
                } else {
                    out += static_cast<char>(0xF0 | (code >> 18));
                    out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
                    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
                    out += static_cast<char>(0x80 | (code & 0x3F));
                }
            } else if (const auto it = m_entities.find(entity); it != m_entities.end()) {
                m_expanded += it->second.size();
                if (m_expanded > max_expanded_bytes)
                    return fail_at(start, "entity expansion exceeds " +
                                              std::to_string(max_expanded_bytes >> 20) +
                                              " MiB in total");
                out += it->second;
            } else {
                return fail_at(start, "unknown entity '&" + std::string(entity) + ";'");
            }
            i = semi;
        }
        return {};
    }

    std::optional<Error> element(XmlElement& e, int depth) {
        if (depth > max_nesting)
            return fail("elements nested deeper than " + std::to_string(max_nesting) + " levels");
        e.position = m_pos;
        advance(); // '<'
        e.name = name();
        if (e.name.empty()) return fail("expected an element name after '<', found " + found());
        for (;;) {
            const bool spaced = !at_end() && std::isspace(static_cast<unsigned char>(peek()));
            skip_space();
            if (starts("/>")) {
                advance(2);
                return {};
            }
            if (peek() == '>') {
                advance();
                break;
            }
            if (at_end()) return fail("<" + e.name + " is not closed by '>'");
            if (!spaced || !name_char(peek()))
                return fail("expected an attribute, '>' or '/>' in <" + e.name + ">, found " +
                            found());
            XmlAttribute a;
            a.name = name();
            skip_space();
            if (peek() != '=')
                return fail("expected '=' after attribute " + a.name + " of <" + e.name +
                            ">, found " + found());
            advance();
            skip_space();
            const char quote = peek();
            if (quote != '"' && quote != '\'')
                return fail("expected a quoted value for attribute " + a.name + ", found " +
                            found());
            advance();
            a.value_start = m_pos;
            const std::size_t start = m_at;
            while (!at_end() && peek() != quote)
                advance();
            if (at_end())
                return fail_at(a.value_start, "the value of attribute " + a.name +
                                                  " is not closed by " + quoted(quote));
            const std::string_view raw = m_text.substr(start, m_at - start);
            advance();
            for (const XmlAttribute& other : e.attributes)
                if (other.name == a.name)
                    return fail_at(a.value_start,
                                   "attribute " + a.name + " given twice in <" + e.name + ">");
            if (auto err = decode(raw, a.value_start, a.value)) return err;
            e.attributes.push_back(std::move(a));
        }
        // Content until the matching end tag.
        for (;;) {
            if (at_end()) return fail_at(e.position, "<" + e.name + "> is never closed");
            if (starts("</")) {
                const XmlPosition end_pos = m_pos;
                advance(2);
                const std::string closing = name();
                skip_space();
                if (closing != e.name)
                    return fail_at(end_pos, "</" + closing + "> does not close <" + e.name +
                                                "> (opened at " + where(e.position) + ")");
                if (peek() != '>')
                    return fail("expected '>' to close </" + closing + ">, found " + found());
                advance();
                return {};
            }
            if (starts("<!--")) {
                if (auto err = skip_past("-->", "a comment '<!--'")) return err;
            } else if (starts("<![CDATA[")) {
                if (auto err = skip_past("]]>", "a CDATA section")) return err;
            } else if (starts("<?")) {
                if (auto err = skip_past("?>", "a processing instruction '<?'")) return err;
            } else if (peek() == '<') {
                XmlElement child;
                if (auto err = element(child, depth + 1)) return err;
                e.children.push_back(std::move(child));
            } else {
                advance(); // text
            }
        }
    }
};

} // namespace

const XmlAttribute* XmlElement::attribute(std::string_view n) const {
    for (const XmlAttribute& a : attributes)
        if (a.name == n) return &a;
    return nullptr;
}

Expected<XmlElement> parse_xml(std::string_view text, std::string_view file_name) {
    return Reader(text, file_name).document();
}

std::string describe_position(XmlPosition start, std::string_view value, std::size_t offset) {
    XmlPosition p = start;
    for (std::size_t i = 0; i < offset && i < value.size(); ++i) {
        if (value[i] == '\n') {
            ++p.line;
            p.column = 1;
        } else {
            ++p.column;
        }
    }
    return where(p);
}

} // namespace mp::exporting
