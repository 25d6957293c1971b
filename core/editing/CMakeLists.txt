# Editing a home: EditorDocument (the home with its undo stack), the document verbs (shared
# corners, doorways on walls) and the undo commands. QtCore/Gui, never Widgets.
musb_core_library(musb_editing QT LINKS musb_document)
