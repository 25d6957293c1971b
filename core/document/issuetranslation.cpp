#include "document/issuetranslation.h"

#include "document/qtstring.h"

#include <QCoreApplication>
#include <QLocale>

#include <optional>

namespace musb::doc {

namespace {

template<typename T>
const T *byId(const std::vector<T> &items, const std::string &id)
{
    for (const T &item : items)
        if (item.id == id)
            return &item;
    return nullptr;
}

/// The feature's name, empty when it has none; nullopt when the id names no feature (a query, a member).
std::optional<std::string> nameOf(const Home &home, const std::string &id)
{
    if (const Region *r = byId(home.regions, id))
        return r->name;
    if (const Resident *r = byId(home.residents, id))
        return r->name;
    if (const RoomClass *c = byId(home.classes, id))
        return c->name;
    if (const Level *l = byId(home.levels, id))
        return l->name;
    if (const Connector *c = byId(home.connectors, id))
        return c->name;
    return std::nullopt;
}

QString render(const IssueText &text, const Home &home);

QString render(const IssueArg &a, const Home &home)
{
    switch (a.kind) {
    case IssueArg::Kind::Words:
        return qs(a.value);
    case IssueArg::Kind::Feature: {
        const QString name = featureName(home, a.value);
        return a.quoted ? QLocale().quoteString(name) : name;
    }
    case IssueArg::Kind::Number:
        return a.decimals < 0 ? QLocale().toString(a.number, 'g', 6) : QLocale().toString(a.number, 'f', a.decimals);
    case IssueArg::Kind::Text:
        return a.text ? render(*a.text, home) : QString();
    }
    return {};
}

QString render(const IssueText &text, const Home &home)
{
    const QString source = QCoreApplication::translate("Issue", text.source);
    QString out;
    for (qsizetype i = 0; i < source.size(); ++i) {
        const QChar c = source.at(i);
        const int n = i + 1 < source.size() ? source.at(i + 1).digitValue() : -1;
        if (c == u'%' && n >= 1 && static_cast<size_t>(n) <= text.args.size()) {
            out += render(text.args[static_cast<size_t>(n - 1)], home);
            ++i;
        } else {
            out += c;
        }
    }
    return out;
}

} // namespace

QString featureName(const Home &home, const std::string &id)
{
    const std::optional<std::string> name = nameOf(home, id);
    return qs(name && !name->empty() ? *name : id);
}

QString translatedText(const IssueText &text, const Home &home)
{
    return text.empty() ? QString() : render(text, home);
}

QString issueText(const Issue &issue, const Home &home)
{
    return issue.text.empty() ? qs(issue.message) : render(issue.text, home);
}

QString issueLine(const Issue &issue, const Home &home)
{
    const QString text = issueText(issue, home);
    if (!nameOf(home, issue.feature))
        return text;
    const QString name = featureName(home, issue.feature);
    if (text.contains(name))
        return text;
    //: a problem after the name of the feature it is about
    return QCoreApplication::translate("Issue", "%1: %2").arg(name, text);
}

} // namespace musb::doc
