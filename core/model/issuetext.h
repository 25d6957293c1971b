#pragma once
// An issue's words as a template with its values, so that the studio can say them in its language.

#include <memory>
#include <string>
#include <vector>

// lupdate finds texts marked QT_TRANSLATE_NOOP("Issue", "...") by the macro's name; without Qt it is
// the text itself (Qt defines it alike, so a file that includes both is fine).
#ifndef QT_TRANSLATE_NOOP
#define QT_TRANSLATE_NOOP(scope, x) x
#endif

namespace musb {

struct IssueText;

/// One value put into an issue's template: words as they are, a feature's id, a number, or a part
/// that is a template itself.
struct IssueArg final
{
    enum class Kind { Words, Feature, Number, Text };
    Kind kind = Kind::Words;
    std::string value;   ///< the words, or the feature's id
    bool quoted = false; ///< a feature's id in quotes
    double number = 0;
    int decimals = -1;   ///< a number's decimals; -1 for its shortest form (%g)
    std::shared_ptr<const IssueText> text;

    std::string english() const;
};

/// A message template in English with %1…%9 (context "Issue" in the studio's catalogue) and its
/// values; english() is the message `musb` prints.
struct IssueText final
{
    const char *source = nullptr;
    std::vector<IssueArg> args = {};

    bool empty() const { return source == nullptr; }
    std::string english() const;
};

/// Puts args into a template's %1…%9, each rendered by `render`.
template<typename Render>
std::string fillTemplate(const char *source, const std::vector<IssueArg> &args, Render render)
{
    std::string out;
    for (const char *p = source; *p; ++p) {
        if (p[0] == '%' && p[1] >= '1' && p[1] <= '9' && static_cast<size_t>(p[1] - '1') < args.size()) {
            out += render(args[static_cast<size_t>(p[1] - '1')]);
            ++p;
        } else {
            out += *p;
        }
    }
    return out;
}

namespace issuearg {

inline IssueArg make(IssueArg::Kind kind, std::string value = {}, bool quoted = false)
{
    IssueArg a;
    a.kind = kind;
    a.value = std::move(value);
    a.quoted = quoted;
    return a;
}
inline IssueArg words(std::string text) { return make(IssueArg::Kind::Words, std::move(text)); }
/// A feature's id as it is (the studio shows its name).
inline IssueArg id(std::string featureId) { return make(IssueArg::Kind::Feature, std::move(featureId)); }
/// A feature's id in quotes (the studio shows its name in quotes).
inline IssueArg quoted(std::string featureId) { return make(IssueArg::Kind::Feature, std::move(featureId), true); }
/// A number with `decimals` decimals, or -1 for its shortest form.
inline IssueArg number(double x, int decimals = -1)
{
    IssueArg a = make(IssueArg::Kind::Number);
    a.number = x;
    a.decimals = decimals;
    return a;
}
inline IssueArg count(size_t n) { return number(static_cast<double>(n), 0); }
inline IssueArg text(IssueText part)
{
    IssueArg a = make(IssueArg::Kind::Text);
    a.text = std::make_shared<const IssueText>(std::move(part));
    return a;
}

} // namespace issuearg

} // namespace musb
