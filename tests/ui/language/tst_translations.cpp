// The German catalogue is complete: lupdate over today's sources adds nothing untranslated, and
// lrelease reports no unfinished or missing entry; the English catalogue holds every plural form
// ("1 room", "3 rooms"), and no plural form anywhere says "room(s)"; lupdate sees every tr() and
// translate() call, in the context the call looks up; every ui/ string a user can see goes through
// tr(). Each check also runs on a planted fault, so that it can fail.

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QTest>

namespace {

const QString sourceDir = QStringLiteral(MUSB_SOURCE_DIR);
const QString catalogue = sourceDir + QStringLiteral("/resources/translations/musb-studio_de.ts");
// English: only the messages with plural forms (lupdate -pluralonly, as the build's update_translations).
const QString pluralCatalogue = sourceDir + QStringLiteral("/resources/translations/musb-studio_en.ts");
// What lupdate reads: the same as the build's update_translations target.
const QStringList translatedDirs = {QStringLiteral("ui"), QStringLiteral("core/document"), QStringLiteral("core/editing"),
                                    QStringLiteral("core/rendering"), QStringLiteral("core/model"), QStringLiteral("core/planning"),
                                    QStringLiteral("core/robotlink"), QStringLiteral("app/studio")};

struct CatalogueReport
{
    int finished = -1;
    int unfinished = -1;
    int untranslated = 0;
    QStringList unfinishedSources;
    QString log;
    QString xml; // the catalogue after lupdate
};

struct Message
{
    QString context;
    QString source;
    QStringList numerusForms; // empty unless the message has plural forms
};

QList<Message> messages(const QString &xml)
{
    QList<Message> result;
    QXmlStreamReader r(xml);
    QString context;
    while (!r.atEnd()) {
        if (r.readNext() != QXmlStreamReader::StartElement)
            continue;
        if (r.name() == QLatin1String("name")) {
            context = r.readElementText();
        } else if (r.name() == QLatin1String("message")) {
            result.append({context, {}, {}});
        } else if (r.name() == QLatin1String("source") && !result.isEmpty()) {
            result.last().source = r.readElementText();
        } else if (r.name() == QLatin1String("numerusform") && !result.isEmpty()) {
            result.last().numerusForms << r.readElementText();
        }
    }
    return result;
}

// What a plural form must not be: empty, or English's "(s)" way round a plural.
QStringList badPluralForms(const QList<Message> &all)
{
    QStringList bad;
    for (const Message &m : all) {
        if (m.numerusForms.isEmpty())
            continue;
        if (m.numerusForms.size() != 2)
            bad << QStringLiteral("%1 forms: %2").arg(m.numerusForms.size()).arg(m.source);
        for (const QString &form : m.numerusForms)
            if (form.trimmed().isEmpty() || form.contains(QLatin1String("(s)")) || form.contains(QLatin1String("(es)"))
                || (m.source.contains(QLatin1String("%n")) && !form.contains(QLatin1String("%n"))))
                bad << QStringLiteral("\"%1\" for %2").arg(form, m.source);
    }
    return bad;
}

QString run(const QString &program, const QStringList &args, bool *ok)
{
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(program, args);
    *ok = p.waitForFinished(120000) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
    return QString::fromUtf8(p.readAll());
}

// lupdate (no obsolete entries) into a copy of the catalogue, then lrelease's report on the copy.
CatalogueReport checkCatalogue(const QString &ts, const QStringList &sources, bool pluralOnly = false)
{
    CatalogueReport r;
    QTemporaryDir tmp;
    const QString copy = tmp.filePath(QFileInfo(ts).fileName());
    if (!QFile::copy(ts, copy)) {
        r.log = QStringLiteral("cannot copy ") + ts;
        return r;
    }
    bool ok = false;
    // The include paths of the build's update_translations, so that lupdate finds each class's header.
    QStringList options{QStringLiteral("-no-obsolete"), QStringLiteral("-locations"), QStringLiteral("none"),
                        QStringLiteral("-I"), sourceDir + QStringLiteral("/ui"),
                        QStringLiteral("-I"), sourceDir + QStringLiteral("/core"),
                        QStringLiteral("-I"), sourceDir};
    if (pluralOnly)
        options << QStringLiteral("-pluralonly");
    r.log = run(QStringLiteral(MUSB_LUPDATE), options + sources + QStringList{QStringLiteral("-ts"), copy}, &ok);
    if (!ok)
        return r;
    r.log += run(QStringLiteral(MUSB_LRELEASE), {copy, QStringLiteral("-qm"), tmp.filePath(QStringLiteral("de.qm"))}, &ok);
    if (!ok)
        return r;
    const QRegularExpressionMatch generated = QRegularExpression(QStringLiteral(R"(Generated (\d+) translation\(s\) \((\d+) finished and (\d+) unfinished\))")).match(r.log);
    if (generated.hasMatch()) {
        r.finished = generated.captured(2).toInt();
        r.unfinished = generated.captured(3).toInt();
    }
    const QRegularExpressionMatch ignored = QRegularExpression(QStringLiteral(R"(Ignored (\d+) untranslated source text)")).match(r.log);
    if (ignored.hasMatch())
        r.untranslated = ignored.captured(1).toInt();
    QFile f(copy);
    if (f.open(QIODevice::ReadOnly)) {
        const QString xml = QString::fromUtf8(f.readAll());
        r.xml = xml;
        static const QRegularExpression open(QStringLiteral(R"(<source>([^<]*)</source>(?:\s*<comment>[^<]*</comment>)?\s*<translation type="unfinished")"));
        for (auto it = open.globalMatch(xml); it.hasNext();)
            r.unfinishedSources << it.next().captured(1);
    }
    return r;
}

struct Literal
{
    int line;
    QString text;
};

// The string literals of C++ source text that a user would read but that reach no tr():
// a literal is user text when it has words separated by a space, or is one capitalised word
// ("Save", "Cancel…"); it is fine as the argument of tr()/translate()/QT_TR_NOOP, in a log
// call, an object name or a style sheet. A line marked `// notr` is skipped (font names, …).
QList<Literal> untranslatedLiterals(const QString &source)
{
    QString code;       // the source with comments removed and each literal replaced by ""
    QList<Literal> found;
    QList<int> starts;  // where each literal's "" stands in code
    int line = 1;
    const int n = int(source.size());
    QString lineText;
    auto lineMarked = [&](int pos) {
        const int end = int(source.indexOf(u'\n', pos));
        const int begin = int(source.lastIndexOf(u'\n', pos)) + 1;
        return source.mid(begin, (end < 0 ? n : end) - begin).contains(QLatin1String("// notr"));
    };
    for (int i = 0; i < n; ++i) {
        const QChar c = source[i];
        if (c == u'\n')
            ++line;
        if (c == u'/' && i + 1 < n && source[i + 1] == u'/') {
            while (i < n && source[i] != u'\n')
                ++i;
            --i;
            continue;
        }
        if (c == u'/' && i + 1 < n && source[i + 1] == u'*') {
            i += 2;
            while (i + 1 < n && !(source[i] == u'*' && source[i + 1] == u'/')) {
                if (source[i] == u'\n')
                    ++line;
                ++i;
            }
            ++i;
            code += u' ';
            continue;
        }
        if (c == u'\'') { // a character literal, '"' among them
            int j = i + 1;
            while (j < n && source[j] != u'\'' && source[j] != u'\n')
                j += source[j] == u'\\' ? 2 : 1;
            code += QStringLiteral("' '");
            i = j;
            continue;
        }
        if (c == u'"') {
            const bool raw = i > 0 && source[i - 1] == u'R';
            QString text;
            int j = i + 1;
            if (raw) {
                const int paren = int(source.indexOf(u'(', j));
                const QString close = u')' + source.mid(j, paren - j) + u'"';
                const int end = int(source.indexOf(close, paren));
                text = source.mid(paren + 1, end - paren - 1);
                line += int(text.count(u'\n'));
                j = end + int(close.size()) - 1;
            } else {
                while (j < n && source[j] != u'"') {
                    if (source[j] == u'\\') {
                        text += source[j + 1] == u'n' ? QChar(u' ') : source[j + 1];
                        j += 2;
                    } else {
                        text += source[j++];
                    }
                }
            }
            if (!lineMarked(i)) {
                found.append({line, text});
                starts.append(int(code.size()));
            }
            code += QStringLiteral("\"\"");
            i = j;
            continue;
        }
        code += c;
    }

    static const QRegularExpression words(QStringLiteral(R"([A-Za-z]{2,}[^\S\n]+[A-Za-z(])"));
    static const QRegularExpression capitalised(QStringLiteral(R"(^&?[A-Z][a-z]+(…|\.\.\.|:)?$)"));
    static const QRegularExpression noise(QStringLiteral(R"(<[^>]*>|%\d|%n|&[a-z]+;)"));
    static const QRegularExpression dateFormat(QStringLiteral(R"(^[dMyhHmsapAPzt\s:.,/\-]+$)"));
    static const QRegularExpression translator(QStringLiteral(
        R"((?:\btr|\btranslate|QT_TR_NOOP|QT_TRANSLATE_NOOP|QT_TR_N_NOOP|QT_TRANSLATE_N_NOOP)\s*\(\s*(?:""\s*,\s*)?(?:""\s*)*$)"));
    static const QRegularExpression exempt(QStringLiteral(
        R"(\b(?:qDebug|qInfo|qWarning|qCritical|qFatal|Q_ASSERT|Q_ASSERT_X|setObjectName|findChild|findChildren|setStyleSheet|QTest|QVERIFY|QCOMPARE)\b)"));
    QList<Literal> result;
    for (qsizetype k = 0; k < found.size(); ++k) {
        QString text = found[k].text;
        text.replace(noise, QStringLiteral(" "));
        const QString t = text.trimmed();
        const bool userText = (words.match(t).hasMatch() || capitalised.match(t).hasMatch())
                              && !(t.contains(QLatin1String("://")) && !t.contains(u' ')) && !t.startsWith(u':') && !t.startsWith(u'/')
                              && !dateFormat.match(t).hasMatch();
        if (!userText)
            continue;
        const QString before = code.left(starts[k]);
        const qsizetype statement = std::max({before.lastIndexOf(u';'), before.lastIndexOf(u'{'), before.lastIndexOf(u'}')});
        const QString context = before.mid(statement + 1);
        if (translator.match(before.right(200)).hasMatch() || exempt.match(context).hasMatch())
            continue;
        result.append(found[k]);
    }
    return result;
}

// The tr()/translate()/QT_TR*_NOOP calls with a literal text whose text lupdate did not put in
// the catalogue (lupdate misreads some calls), or not in the context that translate() looks up.
// A file's own helper `QString name(const char *text) { … translate("Context", text) … }` is
// checked too: lupdate files a helper tr() under the enclosing namespace's context, and reads
// no helper of another name at all.
QStringList unseenByLupdate(const QString &source, const QList<Message> &catalogued)
{
    QSet<QString> texts;
    QSet<QString> pairs;
    for (const Message &m : catalogued) {
        texts.insert(m.source);
        pairs.insert(m.context + u'\n' + m.source);
    }
    static const QRegularExpression comment(QStringLiteral(R"((^|\s)//[^\n]*)"));
    QString code = source;
    code.replace(comment, QStringLiteral("\\1"));
    static const QString literals = QStringLiteral(R"re(((?:"(?:[^"\\]|\\.)*"\s*)+))re");
    static const QRegularExpression trCall(QStringLiteral(R"(\b(?:tr|QT_TR_NOOP|QT_TR_N_NOOP)\s*\(\s*)") + literals);
    static const QRegularExpression translateCall(
        QStringLiteral(R"re(\b(?:translate|QT_TRANSLATE_NOOP|QT_TRANSLATE_N_NOOP)\s*\(\s*"([^"]*)"\s*,\s*)re") + literals);
    static const QRegularExpression piece(QStringLiteral(R"re("((?:[^"\\]|\\.)*)")re"));
    auto text = [](const QString &group) {
        QString t;
        for (auto it = piece.globalMatch(group); it.hasNext();)
            t += it.next().captured(1);
        t.replace(QLatin1String("\\n"), QLatin1String("\n"));
        t.replace(QLatin1String("\\\""), QLatin1String("\""));
        t.replace(QLatin1String("\\\\"), QLatin1String("\\"));
        return t;
    };
    static const QRegularExpression helper(QStringLiteral(
        "QString\\s+(\\w+)\\s*\\(\\s*const\\s+char\\s*\\*\\s*(\\w+)[^)]*\\)\\s*\\{[^}]*?translate\\(\\s*\"([^\"]*)\"\\s*,\\s*(\\w+)"));
    QHash<QString, QString> helpers; // name → the context it looks up
    for (auto it = helper.globalMatch(code); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        if (m.captured(2) == m.captured(4))
            helpers.insert(m.captured(1), m.captured(3));
    }
    QStringList unseen;
    for (auto it = trCall.globalMatch(code); it.hasNext();) {
        const QString t = text(it.next().captured(1));
        if (helpers.contains(QStringLiteral("tr")) ? !pairs.contains(helpers.value(QStringLiteral("tr")) + u'\n' + t) : !texts.contains(t))
            unseen << QStringLiteral("tr(\"%1\")").arg(t);
    }
    for (auto h = helpers.cbegin(); h != helpers.cend(); ++h) {
        if (h.key() == QLatin1String("tr"))
            continue;
        const QRegularExpression call(QStringLiteral(R"(\b)") + h.key() + QStringLiteral(R"(\s*\(\s*)") + literals);
        for (auto it = call.globalMatch(code); it.hasNext();) {
            const QString t = text(it.next().captured(1));
            if (!pairs.contains(h.value() + u'\n' + t))
                unseen << QStringLiteral("%1(\"%2\") in %3").arg(h.key(), t, h.value());
        }
    }
    for (auto it = translateCall.globalMatch(code); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        const QString t = text(m.captured(2));
        if (!pairs.contains(m.captured(1) + u'\n' + t))
            unseen << QStringLiteral("translate(\"%1\", \"%2\")").arg(m.captured(1), t);
    }
    return unseen;
}

QStringList translatedSources()
{
    QStringList files{sourceDir + QStringLiteral("/app/studio/main.cpp")};
    for (const QString &d : translatedDirs) {
        if (d == QLatin1String("app/studio"))
            continue;
        QDirIterator it(sourceDir + u'/' + d, {QStringLiteral("*.cpp"), QStringLiteral("*.h")}, QDir::Files, QDirIterator::Subdirectories);
        while (it.hasNext())
            files << it.next();
    }
    return files;
}

} // namespace

class TestTranslations : public QObject
{
    Q_OBJECT

private slots:
    void catalogueIsComplete()
    {
        QVERIFY2(QFile::exists(catalogue), qPrintable(catalogue));
        QStringList dirs;
        for (const QString &d : translatedDirs)
            dirs << sourceDir + u'/' + d;
        const CatalogueReport r = checkCatalogue(catalogue, dirs);
        qInfo().noquote() << r.log.trimmed();
        QVERIFY2(r.finished > 0, qPrintable(r.log));
        QVERIFY2(r.unfinished == 0 && r.untranslated == 0,
                 qPrintable(QStringLiteral("%1 unfinished, %2 untranslated; translate in %3:\n  %4")
                                .arg(r.unfinished).arg(r.untranslated).arg(catalogue, r.unfinishedSources.join(QStringLiteral("\n  ")))));
    }

    // A string the catalogue has never seen makes the same check fail.
    void catalogueCheckSeesANewString()
    {
        QTemporaryDir tmp;
        QFile f(tmp.filePath(QStringLiteral("planted.cpp")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("#include <QObject>\nclass Planted : public QObject { Q_OBJECT public: QString s() { return tr(\"A sentence nobody has translated\"); } };\n");
        f.close();
        const CatalogueReport r = checkCatalogue(catalogue, {tmp.path()});
        QCOMPARE(r.unfinished + r.untranslated, 1); // lrelease counts a new, empty entry as untranslated
        QCOMPARE(r.unfinishedSources, QStringList{QStringLiteral("A sentence nobody has translated")});
    }

    // English has a catalogue for the plural forms only: every %n message has both, in words.
    void englishPluralsAreComplete()
    {
        QVERIFY2(QFile::exists(pluralCatalogue), qPrintable(pluralCatalogue));
        QStringList dirs;
        for (const QString &d : translatedDirs)
            dirs << sourceDir + u'/' + d;
        const CatalogueReport r = checkCatalogue(pluralCatalogue, dirs, true);
        qInfo().noquote() << r.log.trimmed();
        QVERIFY2(r.finished > 0, qPrintable(r.log));
        QVERIFY2(r.unfinished == 0 && r.untranslated == 0,
                 qPrintable(QStringLiteral("%1 unfinished, %2 untranslated; give both English forms in %3:\n  %4")
                                .arg(r.unfinished).arg(r.untranslated).arg(pluralCatalogue, r.unfinishedSources.join(QStringLiteral("\n  ")))));
        const QList<Message> all = messages(r.xml);
        QVERIFY(!all.isEmpty());
        for (const Message &m : all)
            QVERIFY2(!m.numerusForms.isEmpty(), qPrintable(QStringLiteral("not a plural: ") + m.source));
    }

    void englishPluralCheckSeesANewPlural()
    {
        QTemporaryDir tmp;
        QFile f(tmp.filePath(QStringLiteral("planted.cpp")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("#include <QObject>\nclass Planted : public QObject { Q_OBJECT public:\n"
                "QString s(int n) { return tr(\"%n planted thing(s)\", nullptr, n) + tr(\"No plural here\"); } };\n");
        f.close();
        const CatalogueReport r = checkCatalogue(pluralCatalogue, {tmp.path()}, true);
        QCOMPARE(r.unfinished + r.untranslated, 1);
        QCOMPARE(r.unfinishedSources, QStringList{QStringLiteral("%n planted thing(s)")});
    }

    void pluralFormsAreWords_data()
    {
        QTest::addColumn<QString>("ts");
        QTest::newRow("de") << catalogue;
        QTest::newRow("en") << pluralCatalogue;
    }

    void pluralFormsAreWords()
    {
        QFETCH(QString, ts);
        QFile f(ts);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<Message> all = messages(QString::fromUtf8(f.readAll()));
        QVERIFY(std::count_if(all.begin(), all.end(), [](const Message &m) { return !m.numerusForms.isEmpty(); }) > 20);
        const QStringList bad = badPluralForms(all);
        QVERIFY2(bad.isEmpty(), qPrintable(bad.join(QStringLiteral("\n  "))));
        // The check sees a form left as "room(s)", an empty one, and one without its count.
        const QList<Message> planted{{QStringLiteral("X"), QStringLiteral("%n room(s)"), {QStringLiteral("%n room"), QStringLiteral("%n room(s)")}},
                                     {QStringLiteral("X"), QStringLiteral("%n bed(s)"), {QStringLiteral("%n bed"), QString()}},
                                     {QStringLiteral("X"), QStringLiteral("%n chair(s)"), {QStringLiteral("one chair"), QStringLiteral("%n chairs")}}};
        QCOMPARE(badPluralForms(planted).size(), 3);
    }

    // lupdate misses a call it cannot read, and files a helper tr() under its namespace: both
    // leave a text untranslated on screen although the catalogue looks complete.
    void lupdateSeesEveryCall()
    {
        QStringList dirs;
        for (const QString &d : translatedDirs)
            dirs << sourceDir + u'/' + d;
        const CatalogueReport r = checkCatalogue(catalogue, dirs);
        const QList<Message> all = messages(r.xml);
        QVERIFY2(all.size() > 500, qPrintable(r.log));
        QStringList unseen;
        for (const QString &path : translatedSources()) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadOnly));
            for (const QString &call : unseenByLupdate(QString::fromUtf8(f.readAll()), all))
                unseen << QDir(sourceDir).relativeFilePath(path) + QStringLiteral(": ") + call;
        }
        QVERIFY2(unseen.isEmpty(), qPrintable(QStringLiteral("not in the catalogue as called:\n  ") + unseen.join(QStringLiteral("\n  "))));

        const QList<Message> known{{QStringLiteral("musb::doc"), QStringLiteral("every day"), {}},
                                   {QStringLiteral("musb::ui::X"), QStringLiteral("Two\nlines"), {}}};
        QCOMPARE(unseenByLupdate(QStringLiteral("a = tr(\"every day\"); b = tr(\"Two\\n\"\n \"lines\"); // tr(\"a comment\")"), known), QStringList());
        QCOMPARE(unseenByLupdate(QStringLiteral("QCoreApplication::translate(\"musb::doc\", \"every day\");"), known), QStringList());
        QCOMPARE(unseenByLupdate(QStringLiteral("QCoreApplication::translate(\"musb::doc::Conflict\", \"every day\");"), known).size(), 1);
        QCOMPARE(unseenByLupdate(QStringLiteral("x(QT_TRANSLATE_N_NOOP(\"musb::doc\", \"Move %n rooms\"), n);"), known).size(), 1);
        QCOMPARE(unseenByLupdate(QStringLiteral("tr(\"every night\");"), known).size(), 1);
        // helpers: tr() looking up another context than the namespace's; one lupdate cannot read
        const QString trHelper = QStringLiteral("QString tr(const char *text)\n{\n    return QCoreApplication::translate(\"%1\", text);\n}\n"
                                                "QString f() { return tr(\"every day\"); }");
        QCOMPARE(unseenByLupdate(trHelper.arg(QStringLiteral("musb::doc")), known), QStringList());
        QCOMPARE(unseenByLupdate(trHelper.arg(QStringLiteral("musb::doc::Conflict")), known).size(), 1);
        QCOMPARE(unseenByLupdate(QStringLiteral("QString verbText(const char *source, int n = -1)\n{\n"
                                                "    return QCoreApplication::translate(\"musb::doc\", source, nullptr, n);\n}\n"
                                                "x = verbText(\"every day\"); y = verbText(\"Move 1 vertex\");"), known).size(), 1);
    }

    void scannerFindsUntranslatedText_data()
    {
        QTest::addColumn<QString>("code");
        QTest::addColumn<int>("expected");
        QTest::newRow("plain literal") << QStringLiteral("label->setText(QStringLiteral(\"Find the residents\"));") << 1;
        QTest::newRow("one word") << QStringLiteral("button->setText(\"Save\");") << 1;
        QTest::newRow("ellipsis") << QStringLiteral("menu->addAction(u\"Export…\"_s);") << 1;
        QTest::newRow("arg of tr") << QStringLiteral("tr(\"Saved %1\").arg(QStringLiteral(\"the whole home\"));") << 1;
        QTest::newRow("tr") << QStringLiteral("label->setText(tr(\"Find the residents\"));") << 0;
        QTest::newRow("tr plural") << QStringLiteral("tr(\"%n rooms searched\", nullptr, n);") << 0;
        QTest::newRow("tr concatenated") << QStringLiteral("tr(\"Find the \"\n   \"residents\");") << 0;
        QTest::newRow("translate") << QStringLiteral("QCoreApplication::translate(\"musb::ui::X\", \"Robot found\");") << 0;
        QTest::newRow("noop") << QStringLiteral("static const char *m[] = {QT_TR_NOOP(\"Games room\")};") << 0;
        QTest::newRow("object name") << QStringLiteral("d->setObjectName(QStringLiteral(\"PropertiesDock\"));") << 0;
        QTest::newRow("settings key") << QStringLiteral("s.value(QStringLiteral(\"window/geometry\"));") << 0;
        QTest::newRow("icon") << QStringLiteral("QIcon::fromTheme(QStringLiteral(\"document-new\"));") << 0;
        QTest::newRow("date format") << QStringLiteral("e->setDisplayFormat(QStringLiteral(\"ddd yyyy-MM-dd\"));") << 0;
        QTest::newRow("log") << QStringLiteral("qWarning(\"cannot open the file %s\", p);") << 0;
        QTest::newRow("comment") << QStringLiteral("// \"Find the residents\"\n/* \"Save\" */ int x;") << 0;
        QTest::newRow("marked") << QStringLiteral("font.setFamily(QStringLiteral(\"DejaVu Sans\")); // notr") << 0;
        QTest::newRow("url") << QStringLiteral("QUrl(QStringLiteral(\"ws://localhost:9090/Robot\"));") << 0;
        QTest::newRow("url in a sentence") << QStringLiteral("e->setPlaceholderText(QStringLiteral(\"ws://HOST or wss://HOST\"));") << 1;
        QTest::newRow("char quote") << QStringLiteral("if (c == '\"') label->setText(\"Open home\");") << 1;
    }

    void scannerFindsUntranslatedText()
    {
        QFETCH(QString, code);
        QFETCH(int, expected);
        QCOMPARE(untranslatedLiterals(code).size(), expected);
    }

    void everyUserStringGoesThroughTr()
    {
        QStringList faults;
        for (const QString &d : {QStringLiteral("ui"), QStringLiteral("app/studio")}) {
            QDirIterator it(sourceDir + u'/' + d, {QStringLiteral("*.cpp"), QStringLiteral("*.h")}, QDir::Files, QDirIterator::Subdirectories);
            while (it.hasNext()) {
                const QString path = it.next();
                QFile f(path);
                QVERIFY(f.open(QIODevice::ReadOnly));
                for (const Literal &l : untranslatedLiterals(QString::fromUtf8(f.readAll())))
                    faults << QStringLiteral("%1:%2: \"%3\"").arg(QDir(sourceDir).relativeFilePath(path)).arg(l.line).arg(l.text);
            }
        }
        QVERIFY2(faults.isEmpty(), qPrintable(QStringLiteral("not through tr() (or mark the line // notr):\n  ") + faults.join(QStringLiteral("\n  "))));
    }
};

QTEST_GUILESS_MAIN(TestTranslations)
#include "tst_translations.moc"
