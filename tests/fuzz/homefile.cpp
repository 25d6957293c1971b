// Fuzzes the home-file loader and the validator (SPEC §9): any bytes give a document with its
// faults or a fault of the whole file, never a crash; a home without faults survives a round trip.

#include "fuzzsupport.h"

#include "document/homefile.h"

using namespace musb;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const doc::LoadResult loaded = doc::parseHome(fuzz::bytesOf(data, size));
    if (!loaded.document) {
        fuzz::require(hasErrors(loaded.issues), "a refused file has an error");
        return 0;
    }
    for (const Issue &issue : loaded.issues)
        fuzz::require(!issue.message.empty(), "every parse fault has a message");
    const Issues checked = doc::checkHome(*loaded.document);
    for (const Issue &issue : checked)
        fuzz::require(!issue.message.empty(), "every validation fault has a message");
    if (!loaded.ok() || hasErrors(checked))
        return 0;
    const QByteArray saved = doc::serializeHome(*loaded.document);
    const doc::LoadResult again = doc::parseHome(saved);
    if (!again.ok())
        for (const Issue &issue : again.issues)
            std::fprintf(stderr, "after saving: %s: %s\n", issue.feature.c_str(), issue.message.c_str());
    fuzz::require(again.ok(), "a valid home reads back after saving");
    fuzz::require(doc::serializeHome(*again.document) == saved, "saving is stable");
    return 0;
}
