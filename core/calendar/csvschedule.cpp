#include "csvschedule.h"

#include "itemsource.h"

#include <QCryptographicHash>
#include <QFileInfo>
#include <QHash>
#include <QRegularExpression>

#include <algorithm>
#include <array>

namespace musb::calendar {

namespace {

constexpr std::array kCsvColumns{"resident", "title", "room", "start", "end", "weekdays", "date", "until",
                                 "available", "uid"};

/// The fields of each record (RFC 4180 quoting) with the line each record starts on.
struct CsvRecord
{
    int line = 0;
    QStringList fields;
};

QChar guessSeparator(const QString &header)
{
    int best = 0;
    QChar separator = u',';
    for (const QChar c : {QChar(u','), QChar(u';'), QChar(u'\t')}) {
        const int n = int(header.count(c));
        if (n > best) {
            best = n;
            separator = c;
        }
    }
    return separator;
}

std::vector<CsvRecord> splitCsv(const QString &text)
{
    const QChar sep = guessSeparator(text.section(u'\n', 0, 0));
    std::vector<CsvRecord> records;
    CsvRecord record{1, {}};
    QString field;
    bool quoted = false;
    bool any = false;
    int line = 1;
    for (qsizetype i = 0; i < text.size(); ++i) {
        const QChar c = text[i];
        if (quoted) {
            if (c == u'"' && i + 1 < text.size() && text[i + 1] == u'"') {
                field += u'"';
                ++i;
            } else if (c == u'"') {
                quoted = false;
            } else {
                if (c == u'\n')
                    ++line;
                field += c;
            }
            continue;
        }
        if (c == u'"') {
            quoted = true;
            any = true;
        } else if (c == sep) {
            record.fields << field;
            field.clear();
            any = true;
        } else if (c == u'\n' || c == u'\r') {
            if (c == u'\r' && i + 1 < text.size() && text[i + 1] == u'\n')
                ++i;
            if (any || !field.trimmed().isEmpty()) {
                record.fields << field;
                records.push_back(record);
            }
            record = {++line, {}};
            field.clear();
            any = false;
        } else {
            field += c;
            any = true;
        }
    }
    if (any || !field.trimmed().isEmpty()) {
        record.fields << field;
        records.push_back(record);
    }
    return records;
}

QString csvField(const QString &value)
{
    if (!value.contains(u',') && !value.contains(u'"') && !value.contains(u'\n') && !value.contains(u';'))
        return value;
    QString quoted = value;
    quoted.replace(QLatin1String("\""), QLatin1String("\"\""));
    return u'"' + quoted + u'"';
}

QString columnOf(const QString &header)
{
    const QString h = header.trimmed().toLower();
    static const QHash<QString, QString> aliases{{QStringLiteral("region"), QStringLiteral("room")},
                                                 {QStringLiteral("location"), QStringLiteral("room")},
                                                 {QStringLiteral("days"), QStringLiteral("weekdays")},
                                                 {QStringLiteral("to"), QStringLiteral("until")},
                                                 {QStringLiteral("name"), QStringLiteral("resident")}};
    return aliases.value(h, h);
}

std::optional<bool> yesNo(const QString &text, bool *ok)
{
    const QString t = text.trimmed().toLower();
    *ok = true;
    if (t.isEmpty())
        return std::nullopt;
    if (QStringList{"yes", "y", "true", "1", "x"}.contains(t))
        return true;
    if (QStringList{"no", "n", "false", "0"}.contains(t))
        return false;
    *ok = false;
    return std::nullopt;
}

QString hhmm(Seconds t)
{
    return QString::fromStdString(formatTimeOfDay(t)).endsWith(QLatin1String(":00"))
               ? QString::fromStdString(formatTimeOfDay(t)).left(5)
               : QString::fromStdString(formatTimeOfDay(t));
}

} // namespace

bool isCsvFileName(const QString &fileName)
{
    const QString suffix = QFileInfo(fileName).suffix().toLower();
    return suffix == u"csv" || suffix == u"tsv" || suffix == u"txt";
}

ReadResult readCsv(const QByteArray &bytes, const QString &fileName, const ImportWindow &window)
{
    ReadResult result;
    QString text = QString::fromUtf8(bytes);
    if (text.startsWith(QChar(0xFEFF)))
        text.remove(0, 1);
    const std::vector<CsvRecord> records = splitCsv(text);
    const auto fileProblem = [&](const QString &message) {
        result.problems.push_back({Problem::Severity::Error, fileName, {}, {}, {}, message});
    };
    if (records.empty()) {
        fileProblem(QStringLiteral("the spreadsheet is empty; it needs a header row (%1)")
                        .arg(QString::fromUtf8(csvTemplate()).section(u'\n', 0, 0)));
        return result;
    }
    QHash<QString, int> column;
    for (int i = 0; i < records[0].fields.size(); ++i)
        column.insert(columnOf(records[0].fields[i]), i);
    QStringList missing;
    for (const char *needed : {"resident", "title", "start", "end"})
        if (!column.contains(QLatin1String(needed)))
            missing << QLatin1String(needed);
    if (!missing.isEmpty()) {
        fileProblem(QStringLiteral("not a schedule spreadsheet: the header row lacks the column%1 %2")
                        .arg(missing.size() == 1 ? QString() : QStringLiteral("s"), missing.join(QStringLiteral(", "))));
        return result;
    }
    for (size_t r = 1; r < records.size(); ++r) {
        const CsvRecord &rec = records[r];
        const auto cell = [&](const char *name) {
            const int i = column.value(QLatin1String(name), -1);
            return i >= 0 && i < rec.fields.size() ? rec.fields[i].trimmed() : QString();
        };
        CalendarEntry entry;
        entry.summary = cell("title");
        entry.location = cell("room");
        if (const QString who = cell("resident"); !who.isEmpty())
            entry.residents << who;
        entry.uid = cell("uid");
        if (entry.uid.isEmpty()) {
            const QByteArray content = rec.fields.join(u'\x1f').toUtf8();
            entry.uid = QStringLiteral("csv-")
                        + QString::fromLatin1(QCryptographicHash::hash(content, QCryptographicHash::Sha1).toHex().left(16));
        }
        const QString dateText = cell("date");
        const QString daysText = cell("weekdays");
        const auto fault = [&](const QString &message) {
            result.problems.push_back({Problem::Severity::Error, fileName, entry.uid, entry.summary,
                                       dateText.isEmpty() ? daysText : dateText,
                                       QStringLiteral("line %1: %2").arg(rec.line).arg(message)});
        };
        if (entry.residents.isEmpty()) {
            fault(QStringLiteral("no resident"));
            continue;
        }
        bool ok = true;
        entry.available = yesNo(cell("available"), &ok);
        if (!ok) {
            fault(QStringLiteral("available must be yes or no, not “%1”").arg(cell("available")));
            continue;
        }
        std::optional<Date> date;
        if (!dateText.isEmpty() && !(date = Date::parse(dateText.toStdString()))) {
            fault(QStringLiteral("the date “%1” is not YYYY-MM-DD").arg(dateText));
            continue;
        }
        const QString startText = cell("start");
        const QString endText = cell("end");
        if (startText.isEmpty() && endText.isEmpty()) { // an absence
            if (!date) {
                fault(QStringLiteral("a row without start and end is an absence and needs a date"));
                continue;
            }
            entry.kind = CalendarEntry::Kind::Absence;
            entry.from = *date;
            entry.to = *date;
            if (const QString until = cell("until"); !until.isEmpty()) {
                const auto to = Date::parse(until.toStdString());
                if (!to || *to < *date) {
                    fault(QStringLiteral("until “%1” must be a date (YYYY-MM-DD) not before the date").arg(until));
                    continue;
                }
                entry.to = *to;
            }
            if (entry.to < window.from || window.last() < entry.from)
                ++result.outsideWindow;
            else
                result.entries.push_back(std::move(entry));
            continue;
        }
        const auto start = parseTimeOfDay(startText.toStdString());
        const auto end = parseTimeOfDay(endText.toStdString());
        if (!start || !end) {
            fault(QStringLiteral("start and end must be times HH:MM, not “%1” and “%2”").arg(startText, endText));
            continue;
        }
        if (!(*start < *end)) {
            fault(QStringLiteral("ends at %1, not after it starts at %2").arg(endText, startText));
            continue;
        }
        entry.start = *start;
        entry.end = *end;
        if (date && !daysText.isEmpty()) {
            fault(QStringLiteral("give weekdays or a date, not both"));
            continue;
        }
        bool daysOk = true;
        for (const QString &word : daysText.toLower().split(QRegularExpression(QStringLiteral("[\\s,;/]+")), Qt::SkipEmptyParts)) {
            const auto day = parseWeekday(word.left(3).toStdString());
            if (!day) {
                fault(QStringLiteral("“%1” is not a weekday (mon … sun)").arg(word));
                daysOk = false;
                break;
            }
            if (std::find(entry.days.begin(), entry.days.end(), *day) == entry.days.end())
                entry.days.push_back(*day);
        }
        if (!daysOk)
            continue;
        std::sort(entry.days.begin(), entry.days.end());
        if (entry.days.size() == 7)
            entry.days.clear();
        entry.date = date;
        if (date && !window.contains(*date))
            ++result.outsideWindow;
        else
            result.entries.push_back(std::move(entry));
    }
    return result;
}

QByteArray writeCsv(const doc::HomeDocument &home, const QString &resident)
{
    QStringList lines{QStringList(kCsvColumns.begin(), kCsvColumns.end()).join(u',')};
    for (const Resident &p : home.home.residents) {
        if (!resident.isEmpty() && QString::fromStdString(p.id) != resident)
            continue;
        const QString id = QString::fromStdString(p.id);
        for (size_t i = 0; i < p.schedule.size(); ++i) {
            const ScheduleItem &item = p.schedule[i];
            const ItemSource source = sourceOf(home.extraScheduleItem.value(doc::HomeDocument::itemKey(p.id, qsizetype(i))));
            QStringList days;
            for (const Weekday d : item.days)
                days << QString::fromUtf8(weekdayName(d).data());
            lines << QStringList{id, csvField(QString::fromStdString(item.title)), QString::fromStdString(item.region),
                                 hhmm(item.start), hhmm(item.end), days.join(u' '),
                                 item.date ? QString::fromStdString(item.date->toString()) : QString(), QString(),
                                 item.available ? QStringLiteral("yes") : QStringLiteral("no"),
                                 csvField(source.isEmpty() ? contentUid(p.id, item) : source.uid)}
                         .join(u',');
        }
        for (size_t i = 0; i < p.absent.size(); ++i) {
            const Absence &a = p.absent[i];
            const ItemSource source = sourceOf(home.extraAbsence.value(doc::HomeDocument::itemKey(p.id, qsizetype(i))));
            lines << QStringList{id, csvField(QString::fromStdString(a.reason)), QString(), QString(), QString(),
                                 QString(), QString::fromStdString(a.from.toString()),
                                 QString::fromStdString(a.to.toString()), QString(),
                                 csvField(source.isEmpty() ? contentUid(p.id, a) : source.uid)}
                         .join(u',');
        }
    }
    return (lines.join(u'\n') + u'\n').toUtf8();
}

QByteArray csvTemplate()
{
    return "resident,title,room,start,end,weekdays,date,until,available,uid\n"
           "r01,Breakfast,dining,08:00,09:00,,,,yes,\n"
           "r01,Physiotherapy,nurse,15:45,16:15,mon thu,,,no,\n"
           "r01,Hospital,,,,,2026-03-02,2026-03-04,,\n";
}

} // namespace musb::calendar
