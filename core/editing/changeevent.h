#pragma once
// What changed in an EditorDocument, so that views update only what they must.

namespace musb::doc {

/// The one typed notification an EditorDocument emits; index is the feature's index where it has one.
struct ChangeEvent final
{
    enum class Kind {
        Reset,            ///< everything may have changed (a new document, a bulk edit)
        RegionChanged,    ///< regions[index] changed in place (geometry or properties)
        RegionInserted,   ///< regions[index] is new; later indices shifted up
        RegionRemoved,    ///< regions[index] was removed; later indices shifted down
        DoorwayChanged,
        DoorwayInserted,
        DoorwayRemoved,
        ClassesChanged,   ///< room classes or own_room_weight
        ResidentChanged,  ///< residents[index] (name, room, speed, schedule, absences)
        ResidentInserted,
        ResidentRemoved,
        HomeChanged,      ///< name, parameters, robot start
        MapChanged,       ///< musb.map (the underlay's yaml)
        LevelsChanged,    ///< musb.levels (and which level features name): rebuild per level
        ConnectorsChanged, ///< the lifts and stairs
    };
    Kind kind = Kind::Reset;
    int index = -1;

    bool isRegion() const { return kind >= Kind::RegionChanged && kind <= Kind::RegionRemoved; }
    bool isResident() const { return kind >= Kind::ResidentChanged && kind <= Kind::ResidentRemoved; }
};

} // namespace musb::doc
