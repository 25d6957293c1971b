#pragma once
// What the libFuzzer harnesses share: the bytes as Qt types, the default home, and a check that
// aborts (so that libFuzzer, or the replay test, reports the input) when a property fails.

#include "document/homefile.h"

#include <QByteArray>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace musb::fuzz {

inline QByteArray bytesOf(const uint8_t *data, size_t size)
{
    return QByteArray(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
}

/// A property of every input (e.g. "a refused input says why"); a failure is a finding.
inline void require(bool holds, const char *what)
{
    if (!holds) {
        std::fprintf(stderr, "fuzz property failed: %s\n", what);
        std::abort();
    }
}

/// The checked-in default home, loaded once (MUSB_FLOORPLANS is set by tests/fuzz/CMakeLists.txt).
inline const doc::HomeDocument &defaultHome()
{
    static const doc::HomeDocument home = [] {
        doc::LoadResult loaded = doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json"));
        require(loaded.ok(), "the default home loads");
        return std::move(*loaded.document);
    }();
    return home;
}

} // namespace musb::fuzz
