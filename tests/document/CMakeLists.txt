# One folder per document-layer unit; append one add_subdirectory line per unit.
add_subdirectory(planrenderer)
add_subdirectory(editordocument)
add_subdirectory(navmap)
add_subdirectory(homefile)
add_subdirectory(timeplot)
add_subdirectory(floorverbs)
add_subdirectory(mapunderlay)
add_subdirectory(readerfaults)
