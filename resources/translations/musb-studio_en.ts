<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>musb::doc</name>
    <message numerus="yes">
        <source>Delete %n feature(s)</source>
        <translation>
            <numerusform>Delete %n feature</numerusform>
            <numerusform>Delete %n features</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::doc::FloorVerbs</name>
    <message numerus="yes">
        <source>Move %n vertices</source>
        <translation>
            <numerusform>Move %n vertex</numerusform>
            <numerusform>Move %n vertices</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Delete %n vertices</source>
        <translation>
            <numerusform>Delete %n vertex</numerusform>
            <numerusform>Delete %n vertices</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::ConnectorTool</name>
    <message numerus="yes">
        <source>Lift: %n stop(s) placed. Go to another level (Page Up / Page Down) and click its door there; Enter when done, Esc cancels.</source>
        <translation>
            <numerusform>Lift: %n stop placed. Go to another level (Page Up / Page Down) and click its door there; Enter when done, Esc cancels.</numerusform>
            <numerusform>Lift: %n stops placed. Go to another level (Page Up / Page Down) and click its door there; Enter when done, Esc cancels.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::ExperimentDialog</name>
    <message numerus="yes">
        <source>Running %n simulation(s)…</source>
        <translation>
            <numerusform>Running %n simulation…</numerusform>
            <numerusform>Running %n simulations…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Cancelled after %n run(s): the chart and table show those.</source>
        <translation>
            <numerusform>Cancelled after %n run: the chart and table show it.</numerusform>
            <numerusform>Cancelled after %n runs: the chart and table show those.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n run(s) in %1 s; %2 plans, %3 ms each on average.</source>
        <translation>
            <numerusform>%n run in %1 s; %2 plans, %3 ms each on average.</numerusform>
            <numerusform>%n runs in %1 s; %2 plans, %3 ms each on average.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Running %n day(s), each night learning what the robot saw…</source>
        <translation>
            <numerusform>Running %n day, each night learning what the robot saw…</numerusform>
            <numerusform>Running %n days, each night learning what the robot saw…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Cancelled after %n day(s): the chart shows those.</source>
        <translation>
            <numerusform>Cancelled after %n day: the chart shows those.</numerusform>
            <numerusform>Cancelled after %n days: the chart shows those.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n day(s) in %1 s; the table shows the last day.</source>
        <translation>
            <numerusform>%n day in %1 s; the table shows the last day.</numerusform>
            <numerusform>%n days in %1 s; the table shows the last day.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%v of %m days, %n run(s) a day</source>
        <translation>
            <numerusform>%v of %m days, %n run a day</numerusform>
            <numerusform>%v of %m days, %n runs a day</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::HomeSession</name>
    <message numerus="yes">
        <source>… and %n more</source>
        <translation>
            <numerusform>… and %n more fault</numerusform>
            <numerusform>… and %n more faults</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::LevelBar</name>
    <message numerus="yes">
        <source>%1 (%n problem(s))</source>
        <translation>
            <numerusform>%1 (%n problem)</numerusform>
            <numerusform>%1 (%n problems)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::LevelsPanel</name>
    <message numerus="yes">
        <source>%1 — %n room(s)</source>
        <translation>
            <numerusform>%1 — %n room</numerusform>
            <numerusform>%1 — %n rooms</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::PolygonTool</name>
    <message numerus="yes">
        <source>%n corner(s). Click the first corner or press Enter to close, Backspace removes the last, Esc cancels; or type the next corner.</source>
        <translation>
            <numerusform>%n corner. Click the first corner or press Enter to close, Backspace removes the last, Esc cancels; or type the next corner.</numerusform>
            <numerusform>%n corners. Click the first corner or press Enter to close, Backspace removes the last, Esc cancels; or type the next corner.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::ProblemsPanel</name>
    <message numerus="yes">
        <source>%n error(s), </source>
        <translation>
            <numerusform>%n error, </numerusform>
            <numerusform>%n errors, </numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n warning</numerusform>
            <numerusform>%n warnings</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::PropertiesPanel</name>
    <message numerus="yes">
        <source>%n features selected.</source>
        <translation>
            <numerusform>%n feature selected.</numerusform>
            <numerusform>%n features selected.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::RobotPanel</name>
    <message numerus="yes">
        <source>Searching for %n resident(s)…</source>
        <translation>
            <numerusform>Searching for %n resident…</numerusform>
            <numerusform>Searching for %n residents…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>replanned for the %n resident(s) left: plan %1</source>
        <translation>
            <numerusform>replanned for the %n resident left: plan %1</numerusform>
            <numerusform>replanned for the %n residents left: plan %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 of %n waypoint(s)</source>
        <translation>
            <numerusform>%1 of %n waypoint</numerusform>
            <numerusform>%1 of %n waypoints</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 of %n room(s) searched</source>
        <translation>
            <numerusform>%1 of %n room searched</numerusform>
            <numerusform>%1 of %n rooms searched</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Found %1. The robot keeps to its plan until you replan for the %n remaining.</source>
        <translation>
            <numerusform>Found %1. The robot keeps to its plan until you replan for the %n remaining.</numerusform>
            <numerusform>Found %1. The robot keeps to its plan until you replan for the %n remaining.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;Search ended at %1: %2.&lt;/b&gt; Found %3, not found %4 (%n plan(s) sent).</source>
        <translation>
            <numerusform>&lt;b&gt;Search ended at %1: %2.&lt;/b&gt; Found %3, not found %4 (%n plan sent).</numerusform>
            <numerusform>&lt;b&gt;Search ended at %1: %2.&lt;/b&gt; Found %3, not found %4 (%n plans sent).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source> · %n min left</source>
        <translation>
            <numerusform> · %n min left</numerusform>
            <numerusform> · %n min left</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::RoomClassesPanel</name>
    <message numerus="yes">
        <source>%1 is still used by %n room(s) (%2): give them another class first.</source>
        <translation>
            <numerusform>%1 is still used by %n room (%2): give it another class first.</numerusform>
            <numerusform>%1 is still used by %n rooms (%2): give them another class first.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::ScheduleEditor</name>
    <message numerus="yes">
        <source>Remove %n appointments</source>
        <translation>
            <numerusform>Remove %n appointment</numerusform>
            <numerusform>Remove %n appointments</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Copy %n appointment(s) to other residents</source>
        <translation>
            <numerusform>Copy %n appointment to other residents</numerusform>
            <numerusform>Copy %n appointments to other residents</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Copy %n item(s) to</source>
        <translation>
            <numerusform>Copy %n item to</numerusform>
            <numerusform>Copy %n items to</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::ScheduleImportDialog</name>
    <message numerus="yes">
        <source>%n to add</source>
        <translation>
            <numerusform>%n to add</numerusform>
            <numerusform>%n to add</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n to change</source>
        <translation>
            <numerusform>%n to change</numerusform>
            <numerusform>%n to change</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n to remove</source>
        <translation>
            <numerusform>%n to remove</numerusform>
            <numerusform>%n to remove</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n unchanged</source>
        <translation>
            <numerusform>%n unchanged</numerusform>
            <numerusform>%n unchanged</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n event(s) outside the dates covered</source>
        <translation>
            <numerusform>%n event outside the dates covered</numerusform>
            <numerusform>%n events outside the dates covered</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n problem(s) to fix first (Problems, People, Places); nothing is applied until then.</source>
        <translation>
            <numerusform>%n problem to fix first (Problems, People, Places); nothing is applied until then.</numerusform>
            <numerusform>%n problems to fix first (Problems, People, Places); nothing is applied until then.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Added (%n)</source>
        <translation>
            <numerusform>Added (%n)</numerusform>
            <numerusform>Added (%n)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Changed (%n)</source>
        <translation>
            <numerusform>Changed (%n)</numerusform>
            <numerusform>Changed (%n)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Removed (%n)</source>
        <translation>
            <numerusform>Removed (%n)</numerusform>
            <numerusform>Removed (%n)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Import schedules from %n file(s)</source>
        <translation>
            <numerusform>Import schedules from %n file</numerusform>
            <numerusform>Import schedules from %n files</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::SearchPanel</name>
    <message numerus="yes">
        <source>Plan by %1: %n room(s) entered, %2 searched until %3; planned in %4 ms (%5 ms after the change).</source>
        <translation>
            <numerusform>Plan by %1: %n room entered, %2 searched until %3; planned in %4 ms (%5 ms after the change).</numerusform>
            <numerusform>Plan by %1: %n rooms entered, %2 searched until %3; planned in %4 ms (%5 ms after the change).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::SelectTool</name>
    <message numerus="yes">
        <source>Move %n rooms</source>
        <translation>
            <numerusform>Move %n room</numerusform>
            <numerusform>Move %n rooms</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::SimulationPanel</name>
    <message numerus="yes">
        <source>%1, seed %2: found %3 of %4 · mean search time %5 · %n region(s) entered</source>
        <translation>
            <numerusform>%1, seed %2: found %3 of %4 · mean search time %5 · %n region entered</numerusform>
            <numerusform>%1, seed %2: found %3 of %4 · mean search time %5 · %n regions entered</numerusform>
        </translation>
    </message>
</context>
</TS>
