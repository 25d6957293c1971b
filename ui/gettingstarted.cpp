#include "gettingstarted.h"

#include "editing/editordocument.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSettings>

namespace musb::ui {

namespace {
const QString kTourDone = QStringLiteral("tour/done");
}

GettingStarted::GettingStarted(doc::EditorDocument *document, QWidget *parent)
    : QFrame(parent)
    , m_doc(document)
    , m_text(new QLabel)
    , m_draw(new QPushButton(tr("Draw a room")))
    , m_open(new QPushButton(tr("Open a home file…")))
    , m_database(new QPushButton(tr("Open the care home database")))
    , m_done(new QPushButton(tr("Got it")))
{
    setObjectName(QStringLiteral("GettingStarted"));
    setFrameShape(QFrame::StyledPanel);
    setAutoFillBackground(true);
    QPalette pal = palette();
    pal.setColor(QPalette::Window, QColor(0xe8, 0xf1, 0xfb));
    pal.setColor(QPalette::WindowText, QColor(0x10, 0x20, 0x40));
    setPalette(pal);
    m_text->setWordWrap(true);
    m_text->setTextFormat(Qt::RichText);
    m_text->setObjectName(QStringLiteral("GettingStartedText"));
    auto *buttons = new QHBoxLayout;
    for (QPushButton *b : {m_draw, m_open, m_database, m_done})
        buttons->addWidget(b);
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 3, 8, 3);
    layout->addWidget(m_text, 1);
    layout->addLayout(buttons);

    connect(m_draw, &QPushButton::clicked, this, &GettingStarted::drawRoomRequested);
    connect(m_open, &QPushButton::clicked, this, &GettingStarted::openFileRequested);
    connect(m_database, &QPushButton::clicked, this, &GettingStarted::openDatabaseRequested);
    connect(m_done, &QPushButton::clicked, this, &GettingStarted::dismiss);
    connect(m_doc, &doc::EditorDocument::changed, this, &GettingStarted::refresh);
    refresh();
}

bool GettingStarted::tourDone()
{
    return QSettings().value(kTourDone, false).toBool();
}

void GettingStarted::showTour()
{
    m_tourForced = true;
    m_filled = false;
    refresh();
}

void GettingStarted::dismiss()
{
    QSettings().setValue(kTourDone, true);
    m_tourForced = false;
    m_filled = false;
    refresh();
}

void GettingStarted::refresh()
{
    const bool empty = m_doc->home().regions.empty();
    const Page page = empty ? Page::EmptyHome : (m_tourForced || !tourDone()) ? Page::Tour : Page::None;
    if (page == m_page && m_filled)
        return; // every edit arrives here: only a change of page redoes the band
    m_page = page;
    m_filled = true;
    if (m_page == Page::EmptyHome)
        m_text->setText(tr("<b>This home has no rooms yet.</b> Draw the floor with the Rectangle (R) or "
                           "Polygon (P) tool — over the robot's map if you have one (File → Open map "
                           "underlay) — then add doorways (D) and the residents. Or open a home that "
                           "exists: a home file, or the care home's database.")
                        + QLatin1Char(' ')
                        + tr("<b>Several floors?</b> Add each with <i>Levels</i> → Add level, switch between "
                             "them with Page Up / Page Down, and join them with the Lift (L) or Stairs (T) tool."));
    else if (m_page == Page::Tour)
        m_text->setText(tr("<b>Getting started:</b> <b>1</b> tick whom to find in <i>Search</i>, in order; "
                           "<b>2</b> set start and deadline; <b>3</b> the plan appears on the floor (red: worth "
                           "searching, blue: the robot's path) — drag the time below it; <b>4</b> try it in "
                           "<i>Simulation</i> or send it in <i>Robot</i>."));
    m_draw->setVisible(m_page == Page::EmptyHome);
    m_open->setVisible(m_page == Page::EmptyHome);
    m_database->setVisible(m_page == Page::EmptyHome);
    m_done->setVisible(m_page == Page::Tour);
    setVisible(m_page != Page::None);
}

} // namespace musb::ui
