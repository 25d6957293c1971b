#pragma once
// The first-run tour and the empty-state page: a band above the canvas (never over the floor)
// that says what to do next — draw or open a home when it has no rooms, else the four steps
// from "whom to find" to "send it to the robot".

#include <QFrame>

class QLabel;
class QPushButton;

namespace musb::doc {
class EditorDocument;
}

namespace musb::ui {

/// Shown on the first start (until "Got it") and whenever the home has no rooms; Help → Getting
/// started shows the tour again.
class GettingStarted final : public QFrame
{
    Q_OBJECT
public:
    explicit GettingStarted(doc::EditorDocument *document, QWidget *parent = nullptr);

    enum class Page { None, EmptyHome, Tour };
    Page page() const { return m_page; }
    /// Shows the tour now, whatever was dismissed.
    void showTour();
    /// The tour was dismissed before (QSettings "tour/done").
    static bool tourDone();

signals:
    void drawRoomRequested();
    void openFileRequested();
    void openDatabaseRequested();

private:
    void refresh();
    void dismiss();

    doc::EditorDocument *m_doc;
    QLabel *m_text;
    QPushButton *m_draw;
    QPushButton *m_open;
    QPushButton *m_database;
    QPushButton *m_done;
    Page m_page = Page::None;
    bool m_tourForced = false;
    bool m_filled = false;
};

} // namespace musb::ui
