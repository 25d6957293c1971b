#include "model/issuetext.h"

#include "model/validationtext.h"

namespace musb {

std::string IssueArg::english() const
{
    switch (kind) {
    case Kind::Words:
        return value;
    case Kind::Feature:
        return quoted ? validationtext::inQuotes(value) : value;
    case Kind::Number:
        return decimals < 0 ? validationtext::plain(number) : validationtext::number(number, decimals);
    case Kind::Text:
        return text ? text->english() : std::string();
    }
    return {};
}

std::string IssueText::english() const
{
    return source ? fillTemplate(source, args, [](const IssueArg &a) { return a.english(); }) : std::string();
}

} // namespace musb
