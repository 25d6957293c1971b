#pragma once
// Validation's and the planner's issues in the studio's language, with the names on the floor.

#include "model/home.h"
#include "model/issue.h"

#include <QString>

namespace musb::doc {

/// A feature's name as the floor shows it (a region's, resident's, room class's, level's, lift's
/// or staircase's name), or its id when it has none.
QString featureName(const musb::Home &home, const std::string &id);

/// A template translated (context "Issue"), its numbers in the locale and its features by name.
QString translatedText(const musb::IssueText &text, const musb::Home &home);

/// The issue's text translated (context "Issue"), its numbers in the locale and its features by
/// name; an issue with no template, its English message.
QString issueText(const musb::Issue &issue, const musb::Home &home);

/// issueText() after the name of the feature it is about, "Dining room: …", unless the text names it.
QString issueLine(const musb::Issue &issue, const musb::Home &home);

} // namespace musb::doc
