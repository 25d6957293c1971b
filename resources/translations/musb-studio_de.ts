<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>DatabaseHome</name>
    <message>
        <source>%1 saved this home on %2 since you opened it.</source>
        <translation>%1 hat diese Einrichtung am %2 gespeichert, nachdem Sie sie geöffnet haben.</translation>
    </message>
    <message>
        <source>%1 (copy)</source>
        <translation>%1 (Kopie)</translation>
    </message>
    <message>
        <source>%1 (copy %2)</source>
        <translation>%1 (Kopie %2)</translation>
    </message>
</context>
<context>
    <name>Issue</name>
    <message>
        <source>%1: %2</source>
        <extracomment>a fault after the part of the home file it is in: &quot;region &quot;hall&quot;: …&quot;
----------
a problem after the name of the feature it is about</extracomment>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>mon</source>
        <translation>Mo</translation>
    </message>
    <message>
        <source>tue</source>
        <translation>Di</translation>
    </message>
    <message>
        <source>wed</source>
        <translation>Mi</translation>
    </message>
    <message>
        <source>thu</source>
        <translation>Do</translation>
    </message>
    <message>
        <source>fri</source>
        <translation>Fr</translation>
    </message>
    <message>
        <source>sat</source>
        <translation>Sa</translation>
    </message>
    <message>
        <source>sun</source>
        <translation>So</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
    <message>
        <source>%1 and %2</source>
        <translation>%1 und %2</translation>
    </message>
    <message>
        <source>Region %1 has no room class.</source>
        <translation>Bereich %1 hat keine Raumart.</translation>
    </message>
    <message>
        <source>Region %1 has the unknown room class %2.</source>
        <translation>Bereich %1 hat die unbekannte Raumart %2.</translation>
    </message>
    <message>
        <source>Region %1</source>
        <translation>Bereich %1</translation>
    </message>
    <message>
        <source>%1 has a coordinate that is not a finite number.</source>
        <translation>%1 hat eine Koordinate, die keine endliche Zahl ist.</translation>
    </message>
    <message>
        <source>%1 has a hole; regions with holes are not supported, split it into simple polygons.</source>
        <translation>%1 hat ein Loch; Bereiche mit Löchern werden nicht unterstützt, teilen Sie ihn in einfache Polygone.</translation>
    </message>
    <message>
        <source>%1 has %2 distinct corner points; a region needs at least 3 (it is degenerate).</source>
        <translation>%1 hat %2 verschiedene Eckpunkte; ein Bereich braucht mindestens 3 (er ist entartet).</translation>
    </message>
    <message>
        <source>%1 has an area of %2 m²; it is degenerate (at least %3 m² are needed).</source>
        <translation>%1 hat eine Fläche von %2 m²; er ist entartet (mindestens %3 m² sind nötig).</translation>
    </message>
    <message>
        <source>%1 is self-intersecting: its outline crosses or touches itself; it must be a simple polygon.</source>
        <translation>%1 überschneidet sich selbst: sein Umriss kreuzt oder berührt sich; er muss ein einfaches Polygon sein.</translation>
    </message>
    <message>
        <source>%1 has a spike (an edge that turns back on itself); its outline must be a simple polygon.</source>
        <translation>%1 hat eine Spitze (eine Kante, die auf sich selbst zurückläuft); sein Umriss muss ein einfaches Polygon sein.</translation>
    </message>
    <message>
        <source>%1 is not a simple polygon (its outline touches itself).</source>
        <translation>%1 ist kein einfaches Polygon (sein Umriss berührt sich selbst).</translation>
    </message>
    <message>
        <source>Regions %1 and %2 overlap by %3 m²; regions must not overlap (at most %4 m² shared).</source>
        <translation>Die Bereiche %1 und %2 überlappen sich um %3 m²; Bereiche dürfen sich nicht überlappen (höchstens %4 m² gemeinsam).</translation>
    </message>
    <message>
        <source>Doorway %1</source>
        <translation>Durchgang %1</translation>
    </message>
    <message>
        <source>%1 is %2 m long; a doorway must be at least %3 m.</source>
        <translation>%1 ist %2 m lang; ein Durchgang muss mindestens %3 m lang sein.</translation>
    </message>
    <message>
        <source>%1 does not name the two regions it joins (&quot;between&quot; is incomplete).</source>
        <translation>%1 nennt nicht die zwei Bereiche, die er verbindet („between“ ist unvollständig).</translation>
    </message>
    <message>
        <source>%1 names the unknown region %2.</source>
        <translation>%1 nennt den unbekannten Bereich %2.</translation>
    </message>
    <message>
        <source>%1 names region %2 twice; a doorway joins two different regions.</source>
        <translation>%1 nennt den Bereich %2 zweimal; ein Durchgang verbindet zwei verschiedene Bereiche.</translation>
    </message>
    <message>
        <source>%1 is not on the boundary of region %2: its ends are %3 m and %4 m away from it; both must be within %5 m.</source>
        <translation>%1 liegt nicht auf dem Rand des Bereichs %2: seine Enden sind %3 m und %4 m davon entfernt; beide müssen innerhalb von %5 m liegen.</translation>
    </message>
    <message>
        <source>%1 lies on the boundaries of %2 regions (%3); it is not on the shared boundary of exactly two regions.</source>
        <translation>%1 liegt auf den Rändern von %2 Bereichen (%3); er liegt nicht auf der gemeinsamen Grenze von genau zwei Bereichen.</translation>
    </message>
    <message>
        <source>%1 is said to join %2 and %3, but it lies on no region&apos;s boundary.</source>
        <translation>%1 soll %2 und %3 verbinden, liegt aber auf keinem Bereichsrand.</translation>
    </message>
    <message>
        <source>%1 is said to join %2 and %3, but it lies on the boundary of %4.</source>
        <translation>%1 soll %2 und %3 verbinden, liegt aber auf dem Rand von %4.</translation>
    </message>
    <message>
        <source>robot.start_region is missing; name the region where the robot waits.</source>
        <translation>robot.start_region fehlt; nennen Sie den Bereich, in dem der Roboter wartet.</translation>
    </message>
    <message>
        <source>robot.start_region names the unknown region %1.</source>
        <translation>robot.start_region nennt den unbekannten Bereich %1.</translation>
    </message>
    <message>
        <source>Resident %1</source>
        <translation>Bewohner:in %1</translation>
    </message>
    <message>
        <source>%1 has the speed %2 m/s; it must be positive.</source>
        <translation>%1 hat die Geschwindigkeit %2 m/s; sie muss positiv sein.</translation>
    </message>
    <message>
        <source>%1 has no private room.</source>
        <translation>%1 hat kein Privatzimmer.</translation>
    </message>
    <message>
        <source>%1&apos;s room %2 is not a region of the floor.</source>
        <translation>Das Zimmer %2 von %1 ist kein Bereich des Grundrisses.</translation>
    </message>
    <message>
        <source>%1&apos;s room %2 is of class %3, not the private class.</source>
        <translation>Das Zimmer %2 von %1 hat die Raumart %3, nicht die der Privatzimmer.</translation>
    </message>
    <message>
        <source>Residents %1 and %2 share the private room %3; each resident has a room of their own.</source>
        <translation>Die Bewohner:innen %1 und %2 teilen sich das Privatzimmer %3; jede:r Bewohner:in hat ein eigenes Zimmer.</translation>
    </message>
    <message>
        <source>%1&apos;s absence from %2 to %3 ends before it starts.</source>
        <translation>Die Abwesenheit von %1 vom %2 bis %3 endet, bevor sie beginnt.</translation>
    </message>
    <message>
        <source>Private room %1 has no resident.</source>
        <translation>Privatzimmer %1 hat keine Bewohner:in.</translation>
    </message>
    <message>
        <source>an appointment (%1)</source>
        <translation>ein Termin (%1)</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Resident %1&apos;s %2</source>
        <translation>%2 von Bewohner:in %1</translation>
    </message>
    <message>
        <source>%1 has no region.</source>
        <translation>%1 hat keinen Bereich.</translation>
    </message>
    <message>
        <source>%1 is in the unknown region %2.</source>
        <translation>%1 liegt im unbekannten Bereich %2.</translation>
    </message>
    <message>
        <source>%1 does not end after it starts.</source>
        <translation>%1 endet nicht nach seinem Beginn.</translation>
    </message>
    <message>
        <source>%1 lies outside the day (00:00–24:00).</source>
        <translation>%1 liegt außerhalb des Tages (00:00–24:00).</translation>
    </message>
    <message>
        <source>Resident %1&apos;s %2 and %3 overlap %4.</source>
        <translation>%2 und %3 von Bewohner:in %1 überschneiden sich %4.</translation>
    </message>
    <message>
        <source>every day</source>
        <translation>jeden Tag</translation>
    </message>
    <message>
        <source>on %1</source>
        <translation>am %1</translation>
    </message>
    <message>
        <source>Region %1 has no doorway; nobody can reach it.</source>
        <translation>Bereich %1 hat keinen Durchgang; niemand kann ihn erreichen.</translation>
    </message>
    <message>
        <source>The doorway graph is not connected (parts of %1 regions): %2 is cut off from the rest of the floor.</source>
        <translation>Die Durchgänge verbinden nicht alle Bereiche (Teile mit %1 Bereichen): %2 ist vom übrigen Grundriss abgeschnitten.</translation>
    </message>
    <message>
        <source>The doorway graph is not connected (parts of %1 regions): %2 are cut off from the rest of the floor.</source>
        <translation>Die Durchgänge verbinden nicht alle Bereiche (Teile mit %1 Bereichen): %2 sind vom übrigen Grundriss abgeschnitten.</translation>
    </message>
    <message>
        <source>Resident %1&apos;s room %2 cannot be reached by the robot from %3 (closed doorways, regions the robot may not enter, or no doorway in between).</source>
        <translation>Das Zimmer %2 von Bewohner:in %1 ist für den Roboter von %3 aus nicht erreichbar (geschlossene Durchgänge, Bereiche, die der Roboter nicht betreten darf, oder kein Durchgang dazwischen).</translation>
    </message>
    <message>
        <source>no residents to find</source>
        <translation>keine Bewohner:innen zu suchen</translation>
    </message>
    <message>
        <source>unknown resident: %1</source>
        <translation>unbekannte Bewohner:in: %1</translation>
    </message>
    <message>
        <source>resident %1 is listed twice</source>
        <translation>Bewohner:in %1 ist zweimal aufgeführt</translation>
    </message>
    <message>
        <source>resident %1 is absent on %2 and cannot be searched for</source>
        <translation>Bewohner:in %1 ist am %2 abwesend und kann nicht gesucht werden</translation>
    </message>
    <message>
        <source>unknown start region: %1</source>
        <translation>unbekannter Startbereich: %1</translation>
    </message>
    <message>
        <source>the start must lie within the day</source>
        <translation>der Beginn muss innerhalb des Tages liegen</translation>
    </message>
    <message>
        <source>the deadline must be after the start</source>
        <translation>die Frist muss nach dem Beginn liegen</translation>
    </message>
    <message>
        <source>the deadline is after 24:00</source>
        <translation>die Frist liegt nach 24:00</translation>
    </message>
    <message>
        <source>detection of an unknown resident: %1</source>
        <translation>Sichtung einer unbekannten Bewohner:in: %1</translation>
    </message>
    <message>
        <source>detection in an unknown region: %1</source>
        <translation>Sichtung in einem unbekannten Bereich: %1</translation>
    </message>
    <message>
        <source>the private room %1 of %2 cannot be reached by the robot from %3</source>
        <translation>das Privatzimmer %1 von %2 ist für den Roboter von %3 aus nicht erreichbar</translation>
    </message>
    <message>
        <source>the robot may never enter the private room %1 of %2</source>
        <translation>der Roboter darf das Privatzimmer %1 von %2 nie betreten</translation>
    </message>
    <message>
        <source>%1 is not available at any time between %2 and %3</source>
        <translation>%1 ist zwischen %2 und %3 zu keiner Zeit verfügbar</translation>
    </message>
    <message>
        <source>the deadline passed</source>
        <translation>die Frist ist abgelaufen</translation>
    </message>
    <message>
        <source>everyone was found</source>
        <translation>alle wurden gefunden</translation>
    </message>
    <message>
        <source>the robot cancelled the plan</source>
        <translation>der Roboter hat den Plan abgebrochen</translation>
    </message>
    <message>
        <source>the robot aborted the plan</source>
        <translation>der Roboter hat den Plan aufgegeben</translation>
    </message>
    <message>
        <source>the robot completed its route</source>
        <translation>der Roboter hat seine Route beendet</translation>
    </message>
    <message>
        <source>the robot failed %1 goals in a row (the last: %2); the staff take over the search</source>
        <translation>der Roboter ist an %1 Zielen in Folge gescheitert (zuletzt: %2); das Personal übernimmt die Suche</translation>
    </message>
    <message>
        <source>%1, and no new plan could be made; the staff take over the search</source>
        <translation>%1, und es ließ sich kein neuer Plan erstellen; das Personal übernimmt die Suche</translation>
    </message>
    <message>
        <source>the robot refused the plan: %1</source>
        <translation>der Roboter hat den Plan abgelehnt: %1</translation>
    </message>
    <message>
        <source>%1; the robot may be in %2 between floors, and the staff take over</source>
        <translation>%1; der Roboter ist womöglich in %2 zwischen den Etagen, und das Personal übernimmt</translation>
    </message>
    <message>
        <source>Lift %1</source>
        <translation>Aufzug %1</translation>
    </message>
    <message>
        <source>Stairs %1</source>
        <translation>Treppe %1</translation>
    </message>
    <message>
        <source>%1 has %2 stop; a lift needs at least two.</source>
        <translation>%1 hat %2 Haltepunkt; ein Aufzug braucht mindestens zwei.</translation>
    </message>
    <message>
        <source>%1 has %2 stops; a lift needs at least two.</source>
        <translation>%1 hat %2 Haltepunkte; ein Aufzug braucht mindestens zwei.</translation>
    </message>
    <message>
        <source>%1 has %2 stop; a staircase has exactly two.</source>
        <translation>%1 hat %2 Haltepunkt; eine Treppe hat genau zwei.</translation>
    </message>
    <message>
        <source>%1 has %2 stops; a staircase has exactly two.</source>
        <translation>%1 hat %2 Haltepunkte; eine Treppe hat genau zwei.</translation>
    </message>
    <message>
        <source>%1 has two stops on level %2; it has at most one stop per level.</source>
        <translation>%1 hat zwei Haltepunkte auf Etage %2; je Etage ist höchstens einer erlaubt.</translation>
    </message>
    <message>
        <source>%1&apos;s stop %2</source>
        <translation>Haltepunkt %2 von %1</translation>
    </message>
    <message>
        <source>%1 is on the unknown level %2.</source>
        <translation>%1 liegt auf der unbekannten Etage %2.</translation>
    </message>
    <message>
        <source>%1 names no region.</source>
        <translation>%1 nennt keinen Bereich.</translation>
    </message>
    <message>
        <source>%1 is on level %2, but its region %3 is on level %4.</source>
        <translation>%1 liegt auf Etage %2, sein Bereich %3 aber auf Etage %4.</translation>
    </message>
    <message>
        <source>%1 has a door position that is not a finite number.</source>
        <translation>%1 hat eine Türposition, die keine endliche Zahl ist.</translation>
    </message>
    <message>
        <source>%1&apos;s door (%2, %3) is %4 m from its region %5; it must be within %6 m.</source>
        <translation>Die Tür von %1 (%2, %3) ist %4 m von ihrem Bereich %5 entfernt; erlaubt sind höchstens %6 m.</translation>
    </message>
    <message>
        <source>%1&apos;s %2 is %3 s; it must be a number of seconds, 0 or more.</source>
        <translation>%2 von %1 ist %3 s; es muss eine Zahl von Sekunden sein, 0 oder mehr.</translation>
    </message>
    <message>
        <source>The out_of_service window %1–%2 of lift %3</source>
        <translation>Das Außer-Betrieb-Fenster %1–%2 von Aufzug %3</translation>
    </message>
    <message>
        <source>A level has no id.</source>
        <translation>Eine Etage hat keine Kennung.</translation>
    </message>
    <message>
        <source>A level (%1) has no id.</source>
        <translation>Eine Etage (%1) hat keine Kennung.</translation>
    </message>
    <message>
        <source>The level id %1 is used more than once.</source>
        <translation>Die Etagenkennung %1 wird mehrfach verwendet.</translation>
    </message>
    <message>
        <source>Level %1 has the elevation %2; it must be a number of metres.</source>
        <translation>Etage %1 hat die Höhe %2; sie muss eine Zahl von Metern sein.</translation>
    </message>
    <message>
        <source>Region %1 is on the unknown level %2.</source>
        <translation>Bereich %1 liegt auf der unbekannten Etage %2.</translation>
    </message>
    <message>
        <source>Doorway %1 is on the unknown level %2.</source>
        <translation>Durchgang %1 liegt auf der unbekannten Etage %2.</translation>
    </message>
    <message>
        <source>%1 joins %2 on level %3 and %4 on level %5: a doorway across levels; join levels with a lift or stairs.</source>
        <translation>%1 verbindet %2 auf Etage %3 mit %4 auf Etage %5: ein Durchgang über Etagen hinweg; Etagen verbindet ein Aufzug oder eine Treppe.</translation>
    </message>
    <message>
        <source>Level %1 has no region.</source>
        <translation>Etage %1 hat keinen Bereich.</translation>
    </message>
    <message>
        <source>Level %1 cannot be reached by the robot from %2 (no lift it may ride stops there, or the way to one is closed; the robot never takes stairs).</source>
        <translation>Etage %1 ist für den Roboter von %2 aus nicht erreichbar (dort hält kein Aufzug, den er benutzen darf, oder der Weg dorthin ist gesperrt; der Roboter nimmt nie die Treppe).</translation>
    </message>
    <message>
        <source>%1 is %2; it must be a positive number.</source>
        <translation>%1 ist %2; es muss eine positive Zahl sein.</translation>
    </message>
    <message>
        <source>%1 is %2 %3; it must lie between %4 and %5 %3.</source>
        <translation>%1 ist %2 %3; erlaubt sind %4 bis %5 %3.</translation>
    </message>
    <message>
        <source>The home has %1 %2; at most %3 are supported.</source>
        <translation>Die Einrichtung hat %1 %2; höchstens %3 werden unterstützt.</translation>
    </message>
    <message>
        <source>regions</source>
        <translation>Bereiche</translation>
    </message>
    <message>
        <source>residents</source>
        <translation>Bewohner:innen</translation>
    </message>
    <message>
        <source>%1 is %2; it must lie between 0 and 1.</source>
        <translation>%1 ist %2; erlaubt sind Werte von 0 bis 1.</translation>
    </message>
    <message>
        <source>The planner step dt</source>
        <translation>Der Planungsschritt dt</translation>
    </message>
    <message>
        <source>The schedule analyzer step analyzer_dt</source>
        <translation>Der Schritt der Tagesablauf-Analyse analyzer_dt</translation>
    </message>
    <message>
        <source>The learned-behaviour slot learned_slot</source>
        <translation>Das Zeitfenster des gelernten Verhaltens learned_slot</translation>
    </message>
    <message>
        <source>The search time search_seconds_per_m2</source>
        <translation>Die Suchzeit search_seconds_per_m2</translation>
    </message>
    <message>
        <source>The robot speed</source>
        <translation>Die Geschwindigkeit des Roboters</translation>
    </message>
    <message>
        <source>The robot&apos;s sensing range</source>
        <translation>Die Sensorreichweite des Roboters</translation>
    </message>
    <message>
        <source>The probability p_a of keeping an appointment</source>
        <translation>Die Wahrscheinlichkeit p_a, einen Termin einzuhalten</translation>
    </message>
    <message>
        <source>The rest attractivity factor a</source>
        <translation>Der Attraktivitätsfaktor a fürs Warten</translation>
    </message>
    <message>
        <source>The drive attractivity factor b</source>
        <translation>Der Attraktivitätsfaktor b fürs Fahren</translation>
    </message>
    <message>
        <source>The discount factor gamma</source>
        <translation>Der Diskontfaktor gamma</translation>
    </message>
    <message>
        <source>The learning rate alpha</source>
        <translation>Die Lernrate alpha</translation>
    </message>
    <message>
        <source>musb-belief&apos;s search detection probability search_detect_prob</source>
        <translation>Die Entdeckungswahrscheinlichkeit search_detect_prob von musb-belief</translation>
    </message>
    <message>
        <source>musb-belief&apos;s dwell time dwell_minutes</source>
        <translation>Die Verweildauer dwell_minutes von musb-belief</translation>
    </message>
    <message>
        <source>The search cool-down is %1; it must be 0 or more.</source>
        <translation>Die Sperrzeit zwischen Durchsuchungen ist %1; sie muss 0 oder mehr sein.</translation>
    </message>
    <message>
        <source>The own-room weight is %1; a spare-time weight must not be negative.</source>
        <translation>Das Gewicht des eigenen Zimmers ist %1; ein Freizeitgewicht darf nicht negativ sein.</translation>
    </message>
    <message>
        <source>A room class has no id.</source>
        <translation>Eine Raumart hat keine Kennung.</translation>
    </message>
    <message>
        <source>The room class id %1 is used more than once.</source>
        <translation>Die Raumart-Kennung %1 wird mehrfach verwendet.</translation>
    </message>
    <message>
        <source>Room class %1 has the spare-time weight %2; a spare-time weight must not be negative.</source>
        <translation>Raumart %1 hat das Freizeitgewicht %2; ein Freizeitgewicht darf nicht negativ sein.</translation>
    </message>
    <message>
        <source>No room class is marked private; exactly one class must be the residents&apos; private rooms.</source>
        <translation>Keine Raumart ist als privat markiert; genau eine Raumart muss die der Privatzimmer der Bewohner:innen sein.</translation>
    </message>
    <message>
        <source>The room classes %1 are all marked private; exactly one class may be.</source>
        <translation>Die Raumarten %1 sind alle als privat markiert; das darf nur eine sein.</translation>
    </message>
    <message>
        <source>The spare-time weights (own-room weight included) sum to %1; they must sum to more than 0.</source>
        <translation>Die Freizeitgewichte (mit dem des eigenen Zimmers) ergeben zusammen %1; die Summe muss größer als 0 sein.</translation>
    </message>
    <message>
        <source>A %1 has no id; every region, doorway, lift and staircase needs one.</source>
        <translation>Ohne Kennung: %1; jeder Bereich, jeder Durchgang, jeder Aufzug und jede Treppe braucht eine.</translation>
    </message>
    <message>
        <source>A %1 has no id; every region and doorway needs one.</source>
        <translation>Ohne Kennung: %1; jeder Bereich und jeder Durchgang braucht eine.</translation>
    </message>
    <message>
        <source>The id %1 is used by more than one feature; ids must be unique.</source>
        <translation>Die Kennung %1 wird von mehr als einem Element verwendet; Kennungen müssen eindeutig sein.</translation>
    </message>
    <message>
        <source>The id %1 is used by more than one region or doorway; ids must be unique.</source>
        <translation>Die Kennung %1 wird von mehr als einem Bereich oder Durchgang verwendet; Kennungen müssen eindeutig sein.</translation>
    </message>
    <message>
        <source>region</source>
        <translation>ein Bereich</translation>
    </message>
    <message>
        <source>doorway</source>
        <translation>ein Durchgang</translation>
    </message>
    <message>
        <source>lift</source>
        <translation>ein Aufzug</translation>
    </message>
    <message>
        <source>staircase</source>
        <translation>eine Treppe</translation>
    </message>
    <message>
        <source>A resident has no id.</source>
        <translation>Ein:e Bewohner:in hat keine Kennung.</translation>
    </message>
    <message>
        <source>A resident (%1) has no id.</source>
        <translation>Ein:e Bewohner:in (%1) hat keine Kennung.</translation>
    </message>
    <message>
        <source>The resident id %1 is used more than once.</source>
        <translation>Die Bewohner:innen-Kennung %1 wird mehrfach verwendet.</translation>
    </message>
    <message>
        <source>%1 has %2 corner points; at most %3 are supported.</source>
        <translation>%1 hat %2 Eckpunkte; höchstens %3 werden unterstützt.</translation>
    </message>
    <message>
        <source>%1 has the corner (%2, %3), farther than %4 km from the origin; coordinates are metres on one floor.</source>
        <translation>%1 hat den Eckpunkt (%2, %3), weiter als %4 km vom Ursprung entfernt; Koordinaten sind Meter auf einem Grundriss.</translation>
    </message>
    <message>
        <source>The robot_quiet window %1–%2 of region %3</source>
        <translation>Das Ruhezeiten-Fenster %1–%2 von Bereich %3</translation>
    </message>
    <message>
        <source>%1&apos;s speed</source>
        <translation>Die Gehgeschwindigkeit von %1</translation>
    </message>
    <message>
        <source>cannot read the home file: it is a folder</source>
        <translation>die Einrichtungsdatei kann nicht gelesen werden: sie ist ein Ordner</translation>
    </message>
    <message>
        <source>cannot read the home file: %1</source>
        <extracomment>%1 is the system&apos;s reason (&quot;No such file or directory&quot;)</extracomment>
        <translation>die Einrichtungsdatei kann nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>an array of levels</source>
        <translation>eine Liste von Etagen</translation>
    </message>
    <message>
        <source>level %1</source>
        <translation>Etage %1</translation>
    </message>
    <message>
        <source>lift %1</source>
        <translation>Aufzug %1</translation>
    </message>
    <message>
        <source>stairs %1</source>
        <translation>Treppe %1</translation>
    </message>
    <message>
        <source>the geometry has %1 positions for %2 stops; it needs one door per stop, in the order of &quot;stops&quot;</source>
        <translation>die Geometrie hat %1 Positionen für %2 Haltepunkte; nötig ist eine Tür je Haltepunkt, in der Reihenfolge von „stops“</translation>
    </message>
    <message>
        <source>%1, stop %2</source>
        <extracomment>%1 is a lift or stairs, %2 the stop&apos;s number</extracomment>
        <translation>%1, Haltepunkt %2</translation>
    </message>
    <message>
        <source>must be an object {&quot;level&quot;, &quot;region&quot;}, not %1</source>
        <translation>muss ein Objekt {&quot;level&quot;, &quot;region&quot;} sein, ist aber %1</translation>
    </message>
    <message>
        <source>the geometry must be %1, not %2</source>
        <translation>die Geometrie muss %1 sein, ist aber %2</translation>
    </message>
    <message>
        <source>a MultiPoint of the stops&apos; doors</source>
        <translation>ein MultiPoint der Türen der Haltepunkte</translation>
    </message>
    <message>
        <source>a LineString or MultiPoint of the two ends</source>
        <translation>ein LineString oder MultiPoint der beiden Enden</translation>
    </message>
    <message>
        <source>the %1&apos;s &quot;coordinates&quot; must be an array of [x, y], not %2</source>
        <extracomment>%1 is the geometry&apos;s GeoJSON type: MultiPoint or LineString</extracomment>
        <translation>die „coordinates“ des %1 müssen eine Liste von [x, y] sein, sind aber %2</translation>
    </message>
    <message>
        <source>position %1 of the %2</source>
        <translation>Position %1 des %2</translation>
    </message>
    <message>
        <source>null</source>
        <extracomment>JSON&apos;s null, as it is written in the file</extracomment>
        <translation>null</translation>
    </message>
    <message>
        <source>a boolean</source>
        <translation>ein Wahrheitswert</translation>
    </message>
    <message>
        <source>a number</source>
        <translation>eine Zahl</translation>
    </message>
    <message>
        <source>a string</source>
        <translation>ein Text</translation>
    </message>
    <message>
        <source>an array</source>
        <translation>eine Liste</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>ein Objekt</translation>
    </message>
    <message>
        <source>nothing</source>
        <extracomment>what a home file has where a member is missing</extracomment>
        <translation>nichts</translation>
    </message>
    <message>
        <source>the file is %1 MiB; home files over %2 MiB are refused</source>
        <translation>die Datei ist %1 MiB groß; Einrichtungsdateien über %2 MiB werden abgelehnt</translation>
    </message>
    <message>
        <source>the file is empty; a home file is a GeoJSON FeatureCollection</source>
        <translation>die Datei ist leer; eine Einrichtungsdatei ist eine GeoJSON-FeatureCollection</translation>
    </message>
    <message>
        <source>not valid JSON: %1 at line %2, column %3</source>
        <extracomment>%1 is the JSON parser&apos;s own words (&quot;unterminated object&quot;)</extracomment>
        <translation>kein gültiges JSON: %1 in Zeile %2, Spalte %3</translation>
    </message>
    <message>
        <source>not a GeoJSON FeatureCollection: the top level is %1, not an object</source>
        <translation>keine GeoJSON-FeatureCollection: die oberste Ebene ist %1, kein Objekt</translation>
    </message>
    <message>
        <source>not a GeoJSON FeatureCollection: the member &quot;type&quot; is missing</source>
        <translation>keine GeoJSON-FeatureCollection: das Element „type“ fehlt</translation>
    </message>
    <message>
        <source>not a GeoJSON FeatureCollection: &quot;type&quot; is %1</source>
        <translation>keine GeoJSON-FeatureCollection: „type“ ist %1</translation>
    </message>
    <message>
        <source>not a musb home file: the FeatureCollection has no member &quot;musb&quot;</source>
        <translation>keine musb-Einrichtungsdatei: die FeatureCollection hat kein Element „musb“</translation>
    </message>
    <message>
        <source>not a musb home file: &quot;musb&quot; is %1, not an object</source>
        <translation>keine musb-Einrichtungsdatei: „musb“ ist %1, kein Objekt</translation>
    </message>
    <message>
        <source>the FeatureCollection</source>
        <translation>die FeatureCollection</translation>
    </message>
    <message>
        <source>the FeatureCollection has no member &quot;features&quot;</source>
        <translation>die FeatureCollection hat kein Element „features“</translation>
    </message>
    <message>
        <source>musb.format is missing; it must be &quot;musb-home&quot;</source>
        <translation>musb.format fehlt; es muss &quot;musb-home&quot; sein</translation>
    </message>
    <message>
        <source>musb.format is %1; it must be &quot;musb-home&quot;</source>
        <translation>musb.format ist %1; es muss &quot;musb-home&quot; sein</translation>
    </message>
    <message>
        <source>musb.version is missing; this program reads version 1</source>
        <translation>musb.version fehlt; dieses Programm liest Version 1</translation>
    </message>
    <message>
        <source>musb.version %1 is not supported; this program reads version 1</source>
        <translation>musb.version %1 wird nicht unterstützt; dieses Programm liest Version 1</translation>
    </message>
    <message>
        <source>%1 must be %2, not %3</source>
        <translation>%1 muss %2 sein, ist aber %3</translation>
    </message>
    <message>
        <source>%1 must be an object, not %2</source>
        <translation>%1 muss ein Objekt sein, ist aber %2</translation>
    </message>
    <message>
        <source>%1 has no &quot;id&quot;</source>
        <translation>%1 hat keine Kennung („id“)</translation>
    </message>
    <message>
        <source>%1 has an empty &quot;id&quot;</source>
        <translation>%1 hat eine leere Kennung („id“)</translation>
    </message>
    <message>
        <source>musb.room_classes is missing</source>
        <translation>musb.room_classes fehlt</translation>
    </message>
    <message>
        <source>room class %1</source>
        <translation>Raumart %1</translation>
    </message>
    <message>
        <source>%1 must be a GeoJSON Feature object, not %2</source>
        <translation>%1 muss ein GeoJSON-Feature-Objekt sein, ist aber %2</translation>
    </message>
    <message>
        <source>%1 has no &quot;id&quot;; every region and doorway needs one</source>
        <translation>%1 hat keine Kennung („id“); jeder Bereich und jeder Durchgang braucht eine</translation>
    </message>
    <message>
        <source>%1 has the id %2; an id must be a non-empty string</source>
        <translation>%1 hat die Kennung %2; eine Kennung muss ein nicht leerer Text sein</translation>
    </message>
    <message>
        <source>feature %1: &quot;type&quot; must be &quot;Feature&quot;, not %2</source>
        <translation>Element %1: „type“ muss &quot;Feature&quot; sein, ist aber %2</translation>
    </message>
    <message>
        <source>feature %1 has %2 as &quot;properties&quot;; it needs an object with &quot;kind&quot;</source>
        <translation>Element %1 hat %2 als „properties“; nötig ist ein Objekt mit „kind“</translation>
    </message>
    <message>
        <source>feature %1 has no &quot;kind&quot;; it must be &quot;region&quot;, &quot;doorway&quot;, &quot;lift&quot; or &quot;stairs&quot;</source>
        <translation>Element %1 hat kein „kind“; es muss &quot;region&quot;, &quot;doorway&quot;, &quot;lift&quot; oder &quot;stairs&quot; sein</translation>
    </message>
    <message>
        <source>feature %1 has the unknown kind %2; it must be &quot;region&quot;, &quot;doorway&quot;, &quot;lift&quot; or &quot;stairs&quot;</source>
        <translation>Element %1 hat die unbekannte Art %2; sie muss &quot;region&quot;, &quot;doorway&quot;, &quot;lift&quot; oder &quot;stairs&quot; sein</translation>
    </message>
    <message>
        <source>region %1</source>
        <translation>Bereich %1</translation>
    </message>
    <message>
        <source>doorway %1</source>
        <translation>Durchgang %1</translation>
    </message>
    <message>
        <source>&quot;between&quot; must list exactly two region ids</source>
        <translation>„between“ muss genau zwei Bereichskennungen nennen</translation>
    </message>
    <message>
        <source>the geometry must be a Polygon, not %1</source>
        <translation>die Geometrie muss ein Polygon sein, ist aber %1</translation>
    </message>
    <message>
        <source>the Polygon&apos;s &quot;coordinates&quot; must be an array of rings, each an array of [x, y]</source>
        <translation>die „coordinates“ des Polygons müssen eine Liste von Ringen sein, jeder eine Liste von [x, y]</translation>
    </message>
    <message>
        <source>the polygon has a hole; holes are not supported in version 1</source>
        <translation>das Polygon hat ein Loch; Löcher werden in Version 1 nicht unterstützt</translation>
    </message>
    <message>
        <source>the polygon has %1 holes; holes are not supported in version 1</source>
        <translation>das Polygon hat %1 Löcher; Löcher werden in Version 1 nicht unterstützt</translation>
    </message>
    <message>
        <source>the outer ring has %1 positions; a region may have at most %2 corners</source>
        <translation>der äußere Ring hat %1 Positionen; ein Bereich darf höchstens %2 Ecken haben</translation>
    </message>
    <message>
        <source>position %1 of the outer ring</source>
        <translation>Position %1 des äußeren Rings</translation>
    </message>
    <message>
        <source>the outer ring has %1 positions; a ring needs at least 4 (the first repeated last)</source>
        <translation>der äußere Ring hat %1 Positionen; ein Ring braucht mindestens 4 (die erste am Ende wiederholt)</translation>
    </message>
    <message>
        <source>the geometry must be a LineString of 2 positions, not %1</source>
        <translation>die Geometrie muss ein LineString aus 2 Positionen sein, ist aber %1</translation>
    </message>
    <message>
        <source>the LineString must have exactly 2 positions, not %1</source>
        <translation>der LineString muss genau 2 Positionen haben, nicht %1</translation>
    </message>
    <message>
        <source>position 1 of the LineString</source>
        <translation>Position 1 des LineString</translation>
    </message>
    <message>
        <source>position 2 of the LineString</source>
        <translation>Position 2 des LineString</translation>
    </message>
    <message>
        <source>%1 must be [x, y] with two numbers, not %2</source>
        <translation>%1 muss [x, y] mit zwei Zahlen sein, ist aber %2</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be an array of {&quot;start&quot;, &quot;end&quot;}, not %2</source>
        <translation>„%1“ muss eine Liste von {&quot;start&quot;, &quot;end&quot;} sein, ist aber %2</translation>
    </message>
    <message>
        <source>%1, %2 window %3</source>
        <extracomment>%1 is a region or a lift, %2 the member of the file (&quot;robot_quiet&quot;), %3 the window&apos;s number</extracomment>
        <translation>%1, %2-Fenster %3</translation>
    </message>
    <message>
        <source>must be an object {&quot;start&quot;, &quot;end&quot;}, not %1</source>
        <translation>muss ein Objekt {&quot;start&quot;, &quot;end&quot;} sein, ist aber %1</translation>
    </message>
    <message>
        <source>&quot;residents&quot; must be an array, not %1</source>
        <translation>„residents“ muss eine Liste sein, ist aber %1</translation>
    </message>
    <message>
        <source>resident %1</source>
        <translation>Bewohner:in %1</translation>
    </message>
    <message>
        <source>schedule item %1 must be an object, not %2</source>
        <translation>Termin %1 muss ein Objekt sein, ist aber %2</translation>
    </message>
    <message>
        <source>absence %1 must be an object, not %2</source>
        <translation>Abwesenheit %1 muss ein Objekt sein, ist aber %2</translation>
    </message>
    <message>
        <source>resident %1, schedule item %2</source>
        <translation>Bewohner:in %1, Termin %2</translation>
    </message>
    <message>
        <source>resident %1, schedule item %2 (%3)</source>
        <translation>Bewohner:in %1, Termin %2 (%3)</translation>
    </message>
    <message>
        <source>%1 is not a weekday; use &quot;mon&quot;, &quot;tue&quot;, &quot;wed&quot;, &quot;thu&quot;, &quot;fri&quot;, &quot;sat&quot; or &quot;sun&quot;</source>
        <translation>%1 ist kein Wochentag; möglich sind &quot;mon&quot;, &quot;tue&quot;, &quot;wed&quot;, &quot;thu&quot;, &quot;fri&quot;, &quot;sat&quot; und &quot;sun&quot;</translation>
    </message>
    <message>
        <source>has both &quot;days&quot; and &quot;date&quot;; an item recurs on weekdays or falls on one date</source>
        <translation>hat „days“ und „date“; ein Termin wiederholt sich an Wochentagen oder liegt an einem Datum</translation>
    </message>
    <message>
        <source>resident %1, absence %2</source>
        <translation>Bewohner:in %1, Abwesenheit %2</translation>
    </message>
    <message>
        <source>true or false</source>
        <translation>true oder false</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is %2; a time is &quot;HH:MM&quot; or &quot;HH:MM:SS&quot; between 00:00 and 24:00</source>
        <translation>„%1“ ist %2; eine Uhrzeit ist &quot;HH:MM&quot; oder &quot;HH:MM:SS&quot; zwischen 00:00 und 24:00</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is %2; a date is &quot;YYYY-MM-DD&quot; and must exist in the calendar</source>
        <translation>„%1“ ist %2; ein Datum ist &quot;YYYY-MM-DD&quot; und muss im Kalender vorkommen</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is missing</source>
        <translation>„%1“ fehlt</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be %2, not %3 %4</source>
        <extracomment>%3 is the type the file has and %4 its value: &quot;a string &quot;1&quot;&quot;</extracomment>
        <translation>„%1“ muss %2 sein, ist aber %3: %4</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be %2, not %3</source>
        <translation>„%1“ muss %2 sein, ist aber %3</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be a whole number, not %2</source>
        <translation>„%1“ muss eine ganze Zahl sein, ist aber %2</translation>
    </message>
    <message>
        <source>A weekday&apos;s learned table is used after %1 days of it; it must be from 1 to 366.</source>
        <translation>Die gelernte Tabelle eines Wochentags gilt nach %1 Tagen dieses Wochentags; der Wert muss zwischen 1 und 366 liegen.</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Experiment</source>
        <translation>Experiment</translation>
    </message>
    <message>
        <source>The home has not been prepared for planning yet; try again in a moment.</source>
        <translation>Die Einrichtung ist noch nicht für die Planung vorbereitet; bitte gleich noch einmal versuchen.</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Diagramme</translation>
    </message>
    <message>
        <source>Simulation</source>
        <translation>Simulation</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Simulation</source>
        <translation>&amp;Simulation</translation>
    </message>
    <message>
        <source>&amp;Run the Query in the Simulator</source>
        <translation>Suchanfrage im Simulator &amp;ausführen</translation>
    </message>
    <message>
        <source>&amp;Experiment…</source>
        <translation>&amp;Experiment…</translation>
    </message>
    <message>
        <source>x (m)</source>
        <translation>x (m)</translation>
    </message>
    <message>
        <source>y (m)</source>
        <translation>y (m)</translation>
    </message>
    <message>
        <source>there is no plan to export yet</source>
        <translation>es gibt noch keinen Plan zum Exportieren</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Edit a care home&apos;s floor, residents and schedules.</source>
        <translation>Grundriss, Bewohner:innen und Tagesabläufe einer Pflegeeinrichtung bearbeiten.</translation>
    </message>
    <message>
        <source>A home file to open (default: what was open last, else the database).</source>
        <translation>Eine zu öffnende Einrichtungsdatei (Vorgabe: was zuletzt geöffnet war, sonst die Datenbank).</translation>
    </message>
</context>
<context>
    <name>musb::doc</name>
    <message>
        <source>Add appointment %1 for %2</source>
        <translation>Termin %1 für %2 hinzufügen</translation>
    </message>
    <message>
        <source>Add doorway %1</source>
        <translation>Durchgang %1 hinzufügen</translation>
    </message>
    <message>
        <source>Add room %1</source>
        <translation>Raum %1 hinzufügen</translation>
    </message>
    <message>
        <source>Add resident %1</source>
        <translation>Bewohner:in %1 hinzufügen</translation>
    </message>
    <message>
        <source>Change appointment %1</source>
        <translation>Termin %1 ändern</translation>
    </message>
    <message>
        <source>%1: cannot be read: %2</source>
        <translation>%1: kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>%1: the yaml is over 1 MiB; a nav2 map.yaml has a few lines</source>
        <translation>%1: die YAML-Datei ist größer als 1 MiB; eine nav2-map.yaml hat nur wenige Zeilen</translation>
    </message>
    <message>
        <source>%1: no &quot;image&quot;</source>
        <translation>%1: kein „image“</translation>
    </message>
    <message>
        <source>%1: &quot;resolution&quot; must be a positive number</source>
        <translation>%1: „resolution“ muss eine positive Zahl sein</translation>
    </message>
    <message>
        <source>%1: &quot;origin&quot; must be [x, y, yaw]</source>
        <translation>%1: „origin“ muss [x, y, yaw] sein</translation>
    </message>
    <message>
        <source>%1: &quot;free_thresh&quot; and &quot;occupied_thresh&quot; must satisfy 0 ≤ free &lt; occupied ≤ 1</source>
        <translation>%1: für „free_thresh“ und „occupied_thresh“ muss 0 ≤ free &lt; occupied ≤ 1 gelten</translation>
    </message>
    <message>
        <source>%1: the image %2 has %3 × %4 pixels; maps over 64 megapixels are refused</source>
        <translation>%1: das Bild %2 hat %3 × %4 Pixel; Karten über 64 Megapixel werden abgelehnt</translation>
    </message>
    <message>
        <source>%1: the image %2 cannot be read: %3</source>
        <translation>%1: das Bild %2 kann nicht gelesen werden: %3</translation>
    </message>
    <message>
        <source>%1: the image %2 does not fit in memory</source>
        <translation>%1: das Bild %2 passt nicht in den Speicher</translation>
    </message>
    <message>
        <source>Remove appointment %1</source>
        <translation>Termin %1 entfernen</translation>
    </message>
    <message>
        <source>Remove resident %1</source>
        <translation>Bewohner:in %1 entfernen</translation>
    </message>
    <message>
        <source>Rename %1 to %2</source>
        <translation>%1 in %2 umbenennen</translation>
    </message>
    <message>
        <source>every day</source>
        <translation>jeden Tag</translation>
    </message>
    <message>
        <source>the appointment must end after it starts</source>
        <translation>der Termin muss nach seinem Beginn enden</translation>
    </message>
    <message>
        <source>the appointment must lie inside the day</source>
        <translation>der Termin muss innerhalb des Tages liegen</translation>
    </message>
    <message>
        <source>it overlaps “%1” (%2–%3) of %4 on %5</source>
        <translation>er überschneidet sich mit „%1“ (%2–%3) von %4 am %5</translation>
    </message>
    <message>
        <source>daily</source>
        <translation>täglich</translation>
    </message>
    <message>
        <source>Remove map underlay</source>
        <translation>Hintergrundkarte entfernen</translation>
    </message>
    <message>
        <source>Set map underlay</source>
        <translation>Hintergrundkarte festlegen</translation>
    </message>
    <message numerus="yes">
        <source>Delete %n feature(s)</source>
        <translation>
            <numerusform>%n Element löschen</numerusform>
            <numerusform>%n Elemente löschen</numerusform>
        </translation>
    </message>
    <message>
        <source>larger than %1 MiB</source>
        <translation>größer als %1 MiB</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>the map %1 cannot be read: %2</source>
        <translation>die Karte %1 kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>the map image %1 cannot be read: %2</source>
        <translation>das Kartenbild %1 kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>%1 (the copy stored with the home)</source>
        <translation>%1 (die mit der Einrichtung gespeicherte Kopie)</translation>
    </message>
    <message>
        <source>the map %1 is not stored with the home, and no home file places it: no underlay is drawn; open the map again</source>
        <translation>die Karte %1 ist nicht mit der Einrichtung gespeichert, und keine Einrichtungsdatei verortet sie: es wird keine Hintergrundkarte gezeichnet; öffnen Sie die Karte erneut</translation>
    </message>
    <message>
        <source>; no underlay is drawn</source>
        <translation>; es wird keine Hintergrundkarte gezeichnet</translation>
    </message>
    <message>
        <source>cannot create the folder %1</source>
        <translation>der Ordner %1 kann nicht angelegt werden</translation>
    </message>
    <message>
        <source>schedule</source>
        <translation>Tagesablauf</translation>
    </message>
    <message>
        <source>last seen</source>
        <translation>zuletzt gesehen</translation>
    </message>
    <message>
        <source>learned</source>
        <translation>gelernt</translation>
    </message>
    <message>
        <source>environment</source>
        <translation>Umgebung</translation>
    </message>
    <message>
        <source>Weights of the likelihoods for %1 (Eq. 10–11)</source>
        <translation>Gewichte der Aufenthaltswahrscheinlichkeiten von %1 (Gl. 10–11)</translation>
    </message>
    <message>
        <source>weight</source>
        <translation>Gewicht</translation>
    </message>
    <message>
        <source>Priorities of the residents to find (Eq. 15–16); dotted: not available</source>
        <translation>Prioritäten der gesuchten Bewohner:innen (Gl. 15–16); gepunktet: nicht verfügbar</translation>
    </message>
    <message>
        <source>priority</source>
        <translation>Priorität</translation>
    </message>
    <message>
        <source>Day by day in a home that learns: mean success and censored time, %1 runs a cell</source>
        <translation>Tag für Tag in einer lernenden Einrichtung: mittlerer Erfolg und zensierte Zeit, %1 Läufe je Zelle</translation>
    </message>
    <message>
        <source>N = %1: mean success</source>
        <translation>N = %1: mittlerer Erfolg</translation>
    </message>
    <message>
        <source>N = %1: censored time to find (min)</source>
        <translation>N = %1: zensierte Zeit bis zum Finden (min)</translation>
    </message>
    <message>
        <source>day</source>
        <translation>Tag</translation>
    </message>
    <message>
        <source>Success rate over the deadline (the paper&apos;s Fig. 5), %1 runs per point, ± 1 standard error</source>
        <translation>Erfolgsquote über der Frist (Abb. 5 des Artikels), %1 Läufe je Punkt, ± 1 Standardfehler</translation>
    </message>
    <message>
        <source>deadline (min)</source>
        <translation>Frist (min)</translation>
    </message>
    <message>
        <source>success rate</source>
        <translation>Erfolgsquote</translation>
    </message>
    <message>
        <source>reward</source>
        <translation>Belohnung</translation>
    </message>
    <message>
        <source>Find %1 · %2 %3–%4 from %5 · %6 at %7</source>
        <translation>Suche %1 · %2 %3–%4 ab %5 · %6 um %7</translation>
    </message>
    <message>
        <source>search reward</source>
        <translation>Suchbelohnung</translation>
    </message>
    <message>
        <source>r(R,t) / A(R), per m²</source>
        <translation>r(R,t) / A(R), je m²</translation>
    </message>
    <message>
        <source>%1 in every room: the map is flat</source>
        <translation>%1 in jedem Raum: die Karte ist flach</translation>
    </message>
    <message>
        <source>planned path</source>
        <translation>geplanter Weg</translation>
    </message>
    <message>
        <source>searches, in order</source>
        <translation>Durchsuchungen, der Reihe nach</translation>
    </message>
    <message>
        <source>start</source>
        <translation>Beginn</translation>
    </message>
    <message>
        <source>end</source>
        <translation>Ende</translation>
    </message>
    <message>
        <source>robot not allowed</source>
        <translation>Roboter nicht erlaubt</translation>
    </message>
    <message>
        <source>Plan timeline</source>
        <translation>Zeitleiste des Plans</translation>
    </message>
    <message>
        <source>drive</source>
        <translation>fahren</translation>
    </message>
    <message>
        <source>search</source>
        <translation>suchen</translation>
    </message>
    <message>
        <source>rest</source>
        <translation>warten</translation>
    </message>
    <message>
        <source>M-USB plan</source>
        <translation>M-USB-Plan</translation>
    </message>
    <message>
        <source>The robot&apos;s search plan, drawn by M-USB</source>
        <translation>Der Suchplan des Roboters, gezeichnet von M-USB</translation>
    </message>
    <message>
        <source>level %1 (%2): %3</source>
        <translation>Etage %1 (%2): %3</translation>
    </message>
</context>
<context>
    <name>musb::doc::EditorDocument</name>
    <message>
        <source>Untitled home</source>
        <translation>Unbenannte Einrichtung</translation>
    </message>
</context>
<context>
    <name>musb::doc::FloorVerbs</name>
    <message>
        <source>Move 1 vertex</source>
        <translation>1 Eckpunkt verschieben</translation>
    </message>
    <message numerus="yes">
        <source>Move %n vertices</source>
        <translation>
            <numerusform>%n Eckpunkt verschieben</numerusform>
            <numerusform>%n Eckpunkte verschieben</numerusform>
        </translation>
    </message>
    <message>
        <source>Insert vertex</source>
        <translation>Eckpunkt einfügen</translation>
    </message>
    <message>
        <source>Delete 1 vertex</source>
        <translation>1 Eckpunkt löschen</translation>
    </message>
    <message numerus="yes">
        <source>Delete %n vertices</source>
        <translation>
            <numerusform>%n Eckpunkt löschen</numerusform>
            <numerusform>%n Eckpunkte löschen</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::doc::LevelVerbs</name>
    <message>
        <source>lift</source>
        <translation>Aufzug</translation>
    </message>
    <message>
        <source>stairs</source>
        <translation>Treppe</translation>
    </message>
    <message>
        <source>Ground floor</source>
        <translation>Erdgeschoss</translation>
    </message>
    <message>
        <source>First floor</source>
        <translation>Erster Stock</translation>
    </message>
    <message>
        <source>Second floor</source>
        <translation>Zweiter Stock</translation>
    </message>
    <message>
        <source>Third floor</source>
        <translation>Dritter Stock</translation>
    </message>
    <message>
        <source>Fourth floor</source>
        <translation>Vierter Stock</translation>
    </message>
    <message>
        <source>Floor %1</source>
        <translation>Etage %1</translation>
    </message>
    <message>
        <source>Add level %1</source>
        <translation>Etage %1 hinzufügen</translation>
    </message>
    <message>
        <source>Rename level</source>
        <translation>Etage umbenennen</translation>
    </message>
    <message>
        <source>Change a level&apos;s elevation</source>
        <translation>Höhe einer Etage ändern</translation>
    </message>
    <message>
        <source>Remove a level&apos;s map underlay</source>
        <translation>Hintergrundkarte einer Etage entfernen</translation>
    </message>
    <message>
        <source>Set a level&apos;s map underlay</source>
        <translation>Hintergrundkarte einer Etage setzen</translation>
    </message>
    <message>
        <source>Move level up</source>
        <translation>Etage nach oben verschieben</translation>
    </message>
    <message>
        <source>Move level down</source>
        <translation>Etage nach unten verschieben</translation>
    </message>
    <message>
        <source>Remove level %1</source>
        <translation>Etage %1 entfernen</translation>
    </message>
    <message>
        <source>Add %1</source>
        <translation>%1 hinzufügen</translation>
    </message>
    <message>
        <source>Change %1</source>
        <translation>%1 ändern</translation>
    </message>
    <message>
        <source>Remove %1</source>
        <translation>%1 entfernen</translation>
    </message>
</context>
<context>
    <name>musb::ui::AbstractTool</name>
    <message>
        <source>A room needs at least three corners and some area.</source>
        <translation>Ein Raum braucht mindestens drei Ecken und eine Fläche.</translation>
    </message>
    <message>
        <source>Room %1</source>
        <translation>Raum %1</translation>
    </message>
</context>
<context>
    <name>musb::ui::AppointmentDialog</name>
    <message>
        <source>May be disturbed (available)</source>
        <translation>Darf gestört werden (verfügbar)</translation>
    </message>
    <message>
        <source>Daily</source>
        <translation>Täglich</translation>
    </message>
    <message>
        <source>On weekdays:</source>
        <translation>An Wochentagen:</translation>
    </message>
    <message>
        <source>On one date:</source>
        <translation>An einem Datum:</translation>
    </message>
    <message>
        <source>New appointment</source>
        <translation>Neuer Termin</translation>
    </message>
    <message>
        <source>Edit appointment</source>
        <translation>Termin bearbeiten</translation>
    </message>
    <message>
        <source>Title</source>
        <translation>Titel</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Raum</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Beginn</translation>
    </message>
    <message>
        <source>End</source>
        <translation>Ende</translation>
    </message>
    <message>
        <source>Recurs</source>
        <translation>Wiederholung</translation>
    </message>
    <message>
        <source>Choose at least one weekday.</source>
        <translation>Bitte mindestens einen Wochentag wählen.</translation>
    </message>
    <message>
        <source>Choose the room of the appointment.</source>
        <translation>Bitte den Raum des Termins wählen.</translation>
    </message>
    <message>
        <source>Refused: %1.</source>
        <translation>Abgelehnt: %1.</translation>
    </message>
</context>
<context>
    <name>musb::ui::ConnectorTool</name>
    <message>
        <source>Lift</source>
        <translation>Aufzug</translation>
    </message>
    <message>
        <source>Stairs</source>
        <translation>Treppe</translation>
    </message>
    <message>
        <source>Stairs: click inside the room at one end of the stairs.</source>
        <translation>Treppe: in den Raum an einem Ende der Treppe klicken.</translation>
    </message>
    <message>
        <source>Stairs: go to the other level (Page Up / Page Down) and click the other end.</source>
        <translation>Treppe: zur anderen Etage wechseln (Bild auf / Bild ab) und das andere Ende anklicken.</translation>
    </message>
    <message>
        <source>Lift: click inside the room at the lift&apos;s door.</source>
        <translation>Aufzug: in den Raum an der Aufzugstür klicken.</translation>
    </message>
    <message numerus="yes">
        <source>Lift: %n stop(s) placed. Go to another level (Page Up / Page Down) and click its door there; Enter when done, Esc cancels.</source>
        <translation>
            <numerusform>Aufzug: %n Halt platziert. Zu einer anderen Etage wechseln (Bild auf / Bild ab) und dort die Tür anklicken; Eingabe beendet, Esc bricht ab.</numerusform>
            <numerusform>Aufzug: %n Halte platziert. Zu einer anderen Etage wechseln (Bild auf / Bild ab) und dort die Tür anklicken; Eingabe beendet, Esc bricht ab.</numerusform>
        </translation>
    </message>
    <message>
        <source>Click inside a room: the stop&apos;s door opens into it.</source>
        <translation>In einen Raum klicken: die Tür des Halts öffnet sich in ihn.</translation>
    </message>
    <message>
        <source>A lift or stairs needs stops on two levels at least.</source>
        <translation>Ein Aufzug oder eine Treppe braucht Halte auf mindestens zwei Etagen.</translation>
    </message>
    <message>
        <source>Lift %1</source>
        <translation>Aufzug %1</translation>
    </message>
    <message>
        <source>Stairs %1</source>
        <translation>Treppe %1</translation>
    </message>
    <message>
        <source>%1 placed: set its times in the Levels panel.</source>
        <translation>%1 platziert: die Zeiten im Bereich „Etagen“ einstellen.</translation>
    </message>
    <message>
        <source>stop %1</source>
        <translation>Halt %1</translation>
    </message>
</context>
<context>
    <name>musb::ui::DatabaseDialog</name>
    <message>
        <source>Password</source>
        <translation>Passwort</translation>
    </message>
    <message>
        <source>Open from database</source>
        <translation>Aus Datenbank öffnen</translation>
    </message>
    <message>
        <source>a SQLite file, or postgresql://user@host:5432/database</source>
        <translation>eine SQLite-Datei oder postgresql://benutzer@host:5432/datenbank</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Database</source>
        <translation>Datenbank</translation>
    </message>
    <message>
        <source>A shared home lives in a PostgreSQL database that several workstations use; a save that would overwrite someone else&apos;s newer change is refused and you choose what to keep.</source>
        <translation>Eine gemeinsam genutzte Einrichtung liegt in einer PostgreSQL-Datenbank, auf die mehrere Arbeitsplätze zugreifen. Würde ein Speichern die neuere Änderung eines anderen Arbeitsplatzes überschreiben, wird es abgelehnt, und Sie entscheiden, was erhalten bleibt.</translation>
    </message>
    <message>
        <source>SQLite database</source>
        <translation>SQLite-Datenbank</translation>
    </message>
    <message>
        <source>SQLite databases (*.sqlite *.db *.sqlite3);;All files (*)</source>
        <translation>SQLite-Datenbanken (*.sqlite *.db *.sqlite3);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>only if the server asks for one</source>
        <translation>nur, wenn der Server danach fragt</translation>
    </message>
    <message>
        <source>for PostgreSQL, if the server asks for one</source>
        <translation>für PostgreSQL, wenn der Server danach fragt</translation>
    </message>
    <message>
        <source>a SQLite file needs none</source>
        <translation>eine SQLite-Datei braucht keines</translation>
    </message>
</context>
<context>
    <name>musb::ui::DaySightings</name>
    <message>
        <source>Record sighting of %1</source>
        <translation>Sichtung von %1 erfassen</translation>
    </message>
    <message>
        <source>Remove sighting of %1</source>
        <translation>Sichtung von %1 entfernen</translation>
    </message>
    <message>
        <source>The sighting was not recorded: %1</source>
        <translation>Die Sichtung wurde nicht erfasst: %1</translation>
    </message>
    <message>
        <source>The sighting was not removed: %1</source>
        <translation>Die Sichtung wurde nicht entfernt: %1</translation>
    </message>
    <message>
        <source>The day&apos;s detections could not be read: %1</source>
        <translation>Die Sichtungen des Tages konnten nicht gelesen werden: %1</translation>
    </message>
</context>
<context>
    <name>musb::ui::DoorwayTool</name>
    <message>
        <source>Doorway</source>
        <translation>Durchgang</translation>
    </message>
    <message>
        <source>Doorway placed.</source>
        <translation>Durchgang gesetzt.</translation>
    </message>
    <message>
        <source>Doorways go on a wall two rooms share: hover one until it lights up.</source>
        <translation>Durchgänge liegen auf einer Wand zwischen zwei Räumen: mit der Maus darüberfahren, bis sie aufleuchtet.</translation>
    </message>
    <message>
        <source>Drag doorway end</source>
        <translation>Ende des Durchgangs ziehen</translation>
    </message>
</context>
<context>
    <name>musb::ui::ExperimentChartWidget</name>
    <message>
        <source>The success rates over the deadline (the paper&apos;s Fig. 5) appear here after a run.</source>
        <translation>Die Erfolgsquoten über der Frist (Abb. 5 des Artikels) erscheinen hier nach einem Durchlauf.</translation>
    </message>
</context>
<context>
    <name>musb::ui::ExperimentDialog</name>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Starten</translation>
    </message>
    <message>
        <source>&amp;Cancel run</source>
        <translation>Durchlauf a&amp;bbrechen</translation>
    </message>
    <message>
        <source>Export C&amp;SV…</source>
        <translation>C&amp;SV exportieren…</translation>
    </message>
    <message>
        <source>Export &amp;PNG…</source>
        <translation>&amp;PNG exportieren…</translation>
    </message>
    <message>
        <source>Experiment: M-USB against the simple strategies</source>
        <translation>Experiment: M-USB im Vergleich mit den einfachen Strategien</translation>
    </message>
    <message>
        <source>How many residents each query asks for, e.g. 5, 10, 15</source>
        <translation>Wie viele Bewohner:innen jede Suchanfrage sucht, z. B. 5, 10, 15</translation>
    </message>
    <message>
        <source>Minutes after the start, e.g. 10, 20, 30, 45, 60, 90, 120</source>
        <translation>Minuten nach dem Beginn, z. B. 10, 20, 30, 45, 60, 90, 120</translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>Raster</translation>
    </message>
    <message>
        <source>Residents &amp;N:</source>
        <translation>Bewohner:innen &amp;N:</translation>
    </message>
    <message>
        <source>&amp;Deadlines (min):</source>
        <translation>&amp;Fristen (min):</translation>
    </message>
    <message>
        <source>R&amp;uns per cell:</source>
        <translation>&amp;Durchläufe je Zelle:</translation>
    </message>
    <message>
        <source>Strategies:</source>
        <translation>Strategien:</translation>
    </message>
    <message>
        <source>Start &amp;at:</source>
        <translation>Beginn &amp;um:</translation>
    </message>
    <message>
        <source>Robot &amp;from:</source>
        <translation>Roboter &amp;ab:</translation>
    </message>
    <message>
        <source>S&amp;eed:</source>
        <translation>Start&amp;wert:</translation>
    </message>
    <message>
        <source>Strategy</source>
        <translation>Strategie</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>Mean search time
per found (min)</source>
        <translation>Mittlere Suchzeit
je Fund (min)</translation>
    </message>
    <message>
        <source>Visited regions
per run</source>
        <translation>Besuchte Bereiche
je Durchlauf</translation>
    </message>
    <message>
        <source>Success rate</source>
        <translation>Erfolgsquote</translation>
    </message>
    <message>
        <source>Paper:
time (min)</source>
        <translation>Artikel:
Zeit (min)</translation>
    </message>
    <message>
        <source>Paper:
regions</source>
        <translation>Artikel:
Bereiche</translation>
    </message>
    <message>
        <source>Table 2: over all deadlines&apos; runs of each strategy and N</source>
        <translation>Tabelle 2: über die Durchläufe aller Fristen je Strategie und N</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>%v of %m runs</source>
        <translation>%v von %m Durchläufen</translation>
    </message>
    <message>
        <source>N: give whole numbers separated by commas, e.g. 5, 10, 15.</source>
        <translation>N: ganze Zahlen durch Kommas getrennt angeben, z. B. 5, 10, 15.</translation>
    </message>
    <message>
        <source>Deadlines: give minutes separated by commas, e.g. 10, 20, 30.</source>
        <translation>Fristen: Minuten durch Kommas getrennt angeben, z. B. 10, 20, 30.</translation>
    </message>
    <message>
        <source>Choose at least one strategy.</source>
        <translation>Bitte mindestens eine Strategie wählen.</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>Wird abgebrochen…</translation>
    </message>
    <message>
        <source>The experiment failed: %1</source>
        <translation>Das Experiment ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>no experiment yet</source>
        <translation>noch kein Experiment</translation>
    </message>
    <message>
        <source>Export the runs as CSV</source>
        <translation>Durchläufe als CSV exportieren</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation>%1 konnte nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>Export the chart as PNG</source>
        <translation>Diagramm als PNG exportieren</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message numerus="yes">
        <source>Running %n simulation(s)…</source>
        <translation>
            <numerusform>%n Simulation läuft…</numerusform>
            <numerusform>%n Simulationen laufen…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Cancelled after %n run(s): the chart and table show those.</source>
        <translation>
            <numerusform>Nach %n Durchlauf abgebrochen: Diagramm und Tabelle zeigen ihn.</numerusform>
            <numerusform>Nach %n Durchläufen abgebrochen: Diagramm und Tabelle zeigen diese.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n run(s) in %1 s; %2 plans, %3 ms each on average.</source>
        <translation>
            <numerusform>%n Durchlauf in %1 s; %2 Pläne, im Mittel je %3 ms.</numerusform>
            <numerusform>%n Durchläufe in %1 s; %2 Pläne, im Mittel je %3 ms.</numerusform>
        </translation>
    </message>
    <message>
        <source>Run the grid on this many days from the preview&apos;s date in a home that learns each night; the planner that learns also runs without learning, on the same draws</source>
        <translation>Das Raster an so vielen Tagen ab dem Datum der Vorschau in einem Heim durchlaufen, das jede Nacht lernt; der lernende Planer läuft auch ohne Lernen, mit denselben Zufallszügen</translation>
    </message>
    <message>
        <source>The paper&apos;s</source>
        <translation>Wie im Artikel</translation>
    </message>
    <message>
        <source>With habits</source>
        <translation>Mit Gewohnheiten</translation>
    </message>
    <message>
        <source>Staff sightings of true positions in the hour before each search</source>
        <translation>Sichtungen durch das Personal (wahre Orte) in der Stunde vor jeder Suche</translation>
    </message>
    <message>
        <source>Da&amp;ys:</source>
        <translation>&amp;Tage:</translation>
    </message>
    <message>
        <source>&amp;World:</source>
        <translation>&amp;Welt:</translation>
    </message>
    <message>
        <source>S&amp;taff sightings:</source>
        <translation>Sichtungen durch &amp;Personal:</translation>
    </message>
    <message>
        <source>%v of %m days</source>
        <translation>%v von %m Tagen</translation>
    </message>
    <message numerus="yes">
        <source>Running %n day(s), each night learning what the robot saw…</source>
        <translation>
            <numerusform>Läuft %n Tag, jede Nacht lernend, was der Roboter sah…</numerusform>
            <numerusform>Läuft %n Tage, jede Nacht lernend, was der Roboter sah…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Cancelled after %n day(s): the chart shows those.</source>
        <translation>
            <numerusform>Nach %n Tag abgebrochen: das Diagramm zeigt ihn.</numerusform>
            <numerusform>Nach %n Tagen abgebrochen: das Diagramm zeigt diese.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n day(s) in %1 s; the table shows the last day.</source>
        <translation>
            <numerusform>%n Tag in %1 s; die Tabelle zeigt den letzten Tag.</numerusform>
            <numerusform>%n Tage in %1 s; die Tabelle zeigt den letzten Tag.</numerusform>
        </translation>
    </message>
    <message>
        <source>With habits, each resident keeps 1–3 habits that no schedule says</source>
        <translation>Mit Gewohnheiten hat jede Bewohnerin 1–3 Gewohnheiten, die kein Terminplan nennt</translation>
    </message>
    <message>
        <source>the grid&apos;s fields are not complete</source>
        <translation>die Felder des Rasters sind nicht vollständig</translation>
    </message>
    <message numerus="yes">
        <source>%v of %m days, %n run(s) a day</source>
        <translation>
            <numerusform>%v von %m Tagen, %n Lauf pro Tag</numerusform>
            <numerusform>%v von %m Tagen, %n Läufe pro Tag</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::FloorToolBars</name>
    <message>
        <source>Snapping</source>
        <translation>Einrasten</translation>
    </message>
    <message>
        <source>Snapping (hold Ctrl to invert)</source>
        <translation>Einrasten (Strg gedrückt halten zum Umkehren)</translation>
    </message>
    <message>
        <source>Snap to grid</source>
        <translation>Am Raster einrasten</translation>
    </message>
    <message>
        <source>Snap to vertices</source>
        <translation>An Eckpunkten einrasten</translation>
    </message>
    <message>
        <source>Snap to edges</source>
        <translation>An Kanten einrasten</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Grid size</source>
        <translation>Rasterweite</translation>
    </message>
    <message>
        <source>New features</source>
        <translation>Neue Elemente</translation>
    </message>
    <message>
        <source> New room: </source>
        <translation> Neuer Raum: </translation>
    </message>
    <message>
        <source>The class of the rooms you draw</source>
        <translation>Die Raumart der Räume, die Sie zeichnen</translation>
    </message>
    <message>
        <source> Doorway: </source>
        <translation> Durchgang: </translation>
    </message>
    <message>
        <source>Width of a doorway placed with a click</source>
        <translation>Breite eines per Klick gesetzten Durchgangs</translation>
    </message>
    <message>
        <source>Map underlay</source>
        <translation>Hintergrundkarte</translation>
    </message>
    <message>
        <source>Open map underlay…</source>
        <translation>Hintergrundkarte öffnen…</translation>
    </message>
    <message>
        <source> Opacity </source>
        <translation> Deckkraft </translation>
    </message>
    <message>
        <source>Lock</source>
        <translation>Sperren</translation>
    </message>
    <message>
        <source>A locked underlay cannot be replaced, removed or faded by accident</source>
        <translation>Eine gesperrte Hintergrundkarte kann nicht versehentlich ersetzt, entfernt oder ausgeblendet werden</translation>
    </message>
</context>
<context>
    <name>musb::ui::FloorView</name>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
</context>
<context>
    <name>musb::ui::GettingStarted</name>
    <message>
        <source>Draw a room</source>
        <translation>Raum zeichnen</translation>
    </message>
    <message>
        <source>Open a home file…</source>
        <translation>Einrichtungsdatei öffnen…</translation>
    </message>
    <message>
        <source>Open the care home database</source>
        <translation>Datenbank der Einrichtung öffnen</translation>
    </message>
    <message>
        <source>Got it</source>
        <translation>Verstanden</translation>
    </message>
    <message>
        <source>&lt;b&gt;This home has no rooms yet.&lt;/b&gt; Draw the floor with the Rectangle (R) or Polygon (P) tool — over the robot&apos;s map if you have one (File → Open map underlay) — then add doorways (D) and the residents. Or open a home that exists: a home file, or the care home&apos;s database.</source>
        <translation>&lt;b&gt;Diese Einrichtung hat noch keine Räume.&lt;/b&gt; Zeichnen Sie den Grundriss mit dem Rechteck- (R) oder Vieleck-Werkzeug (P) — auf der Karte des Roboters, falls Sie eine haben (Datei → Hintergrundkarte öffnen) — und fügen Sie dann Durchgänge (D) und die Bewohner:innen hinzu. Oder öffnen Sie eine bestehende Einrichtung: eine Einrichtungsdatei oder die Datenbank der Einrichtung.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Getting started:&lt;/b&gt; &lt;b&gt;1&lt;/b&gt; tick whom to find in &lt;i&gt;Search&lt;/i&gt;, in order; &lt;b&gt;2&lt;/b&gt; set start and deadline; &lt;b&gt;3&lt;/b&gt; the plan appears on the floor (red: worth searching, blue: the robot&apos;s path) — drag the time below it; &lt;b&gt;4&lt;/b&gt; try it in &lt;i&gt;Simulation&lt;/i&gt; or send it in &lt;i&gt;Robot&lt;/i&gt;.</source>
        <translation>&lt;b&gt;Erste Schritte:&lt;/b&gt; &lt;b&gt;1&lt;/b&gt; unter &lt;i&gt;Suche&lt;/i&gt; der Reihe nach ankreuzen, wer gefunden werden soll; &lt;b&gt;2&lt;/b&gt; Beginn und Frist festlegen; &lt;b&gt;3&lt;/b&gt; der Plan erscheint auf dem Grundriss (rot: lohnt die Suche, blau: Weg des Roboters) — die Zeit darunter verschieben; &lt;b&gt;4&lt;/b&gt; unter &lt;i&gt;Simulation&lt;/i&gt; ausprobieren oder unter &lt;i&gt;Roboter&lt;/i&gt; senden.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Several floors?&lt;/b&gt; Add each with &lt;i&gt;Levels&lt;/i&gt; → Add level, switch between them with Page Up / Page Down, and join them with the Lift (L) or Stairs (T) tool.</source>
        <translation>&lt;b&gt;Mehrere Etagen?&lt;/b&gt; Jede unter &lt;i&gt;Etagen&lt;/i&gt; → Etage hinzufügen anlegen, mit Bild auf / Bild ab zwischen ihnen wechseln und sie mit dem Werkzeug Aufzug (L) oder Treppe (T) verbinden.</translation>
    </message>
</context>
<context>
    <name>musb::ui::HeatLegend</name>
    <message>
        <source>%1 at %2</source>
        <translation>%1 um %2</translation>
    </message>
    <message>
        <source>planned path (passed: grey)</source>
        <translation>geplanter Weg (grau: gefahren)</translation>
    </message>
    <message>
        <source>searches, in order</source>
        <translation>Durchsuchungen, der Reihe nach</translation>
    </message>
    <message>
        <source>robot at this time</source>
        <translation>Roboter zu dieser Zeit</translation>
    </message>
    <message>
        <source>white low · red high</source>
        <translation>weiß niedrig · rot hoch</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
    <message>
        <source>%1 in every room: the map is flat</source>
        <translation>%1 in jedem Raum: die Karte ist flach</translation>
    </message>
    <message>
        <source>robot&apos;s plan, replanned after each find</source>
        <translation>Plan des Roboters, nach jedem Fund neu geplant</translation>
    </message>
</context>
<context>
    <name>musb::ui::Heatmap</name>
    <message>
        <source>Search reward</source>
        <translation>Suchbelohnung</translation>
    </message>
    <message>
        <source>r(R,t) / A(R), per m²</source>
        <translation>r(R,t) / A(R), je m²</translation>
    </message>
    <message>
        <source>Where the resident is likely to be</source>
        <translation>Wo sich die Bewohner:in wahrscheinlich aufhält</translation>
    </message>
    <message>
        <source>From the schedule alone</source>
        <translation>Nur nach dem Tagesablauf</translation>
    </message>
    <message>
        <source>From where they were last seen</source>
        <translation>Nach der letzten Sichtung</translation>
    </message>
    <message>
        <source>From learned habits</source>
        <translation>Nach erlernten Gewohnheiten</translation>
    </message>
    <message>
        <source>From the kinds of rooms</source>
        <translation>Nach den Raumarten</translation>
    </message>
    <message>
        <source>Where residents can be found now</source>
        <translation>Wo Bewohner:innen jetzt verfügbar sind</translation>
    </message>
    <message>
        <source>What the robot earns by searching each room now, per m² (Eq. 17)</source>
        <translation>Was das Durchsuchen jedes Raums dem Roboter jetzt einbringt, je m² (Gl. 17)</translation>
    </message>
    <message>
        <source>All four sources combined, weighted by how sure each is (L, Eq. 12)</source>
        <translation>Alle vier Quellen zusammen, gewichtet nach ihrer Verlässlichkeit (L, Gl. 12)</translation>
    </message>
    <message>
        <source>Appointments and the walks between them (L_s, Eq. 3)</source>
        <translation>Termine und die Wege dazwischen (L_s, Gl. 3)</translation>
    </message>
    <message>
        <source>Spreading out from the last sighting (L_lkr, Eq. 4)</source>
        <translation>Ausbreitung von der letzten Sichtung aus (L_lkr, Gl. 4)</translation>
    </message>
    <message>
        <source>Where the resident was found on earlier days at this time (L_l, Eq. 5–6)</source>
        <translation>Wo die Bewohner:in an früheren Tagen um diese Zeit angetroffen wurde (L_l, Gl. 5–6)</translation>
    </message>
    <message>
        <source>Spare time by room class, own room first (L_env, Eq. 7–9)</source>
        <translation>Freizeit nach Raumart, das eigene Zimmer zuerst (L_env, Gl. 7–9)</translation>
    </message>
    <message>
        <source>The residents to find who may be disturbed now, added up</source>
        <translation>Die gesuchten Bewohner:innen, die jetzt gestört werden dürfen, zusammengezählt</translation>
    </message>
    <message>
        <source>likelihood, added over the residents who may be disturbed</source>
        <translation>Aufenthaltswahrscheinlichkeit, summiert über die Bewohner:innen, die gestört werden dürfen</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>probability of being in each room</source>
        <translation>Wahrscheinlichkeit des Aufenthalts in jedem Raum</translation>
    </message>
</context>
<context>
    <name>musb::ui::HomeSession</name>
    <message>
        <source>Cannot open %1</source>
        <translation>%1 kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>%1 has faults</source>
        <translation>%1 enthält Fehler</translation>
    </message>
    <message>
        <source>The home was opened as far as it could be read; fix these and save:
%1</source>
        <translation>Die Einrichtung wurde geöffnet, soweit sie lesbar war; bitte Folgendes beheben und speichern:
%1</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <source>Cannot save %1</source>
        <translation>%1 kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Open from database</source>
        <translation>Aus Datenbank öffnen</translation>
    </message>
    <message>
        <source>Home:</source>
        <translation>Einrichtung:</translation>
    </message>
    <message>
        <source>Cannot open the database</source>
        <translation>Die Datenbank kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>%1 holds no home yet (musb db import puts one there).</source>
        <translation>%1 enthält noch keine Einrichtung (musb db import legt eine an).</translation>
    </message>
    <message>
        <source>%1 holds no home named %2.</source>
        <translation>%1 enthält keine Einrichtung namens %2.</translation>
    </message>
    <message>
        <source>Opened %1 from %2</source>
        <translation>%1 aus %2 geöffnet</translation>
    </message>
    <message>
        <source>the database %1 holds no home yet</source>
        <translation>die Datenbank %1 enthält noch keine Einrichtung</translation>
    </message>
    <message>
        <source>New home</source>
        <translation>Neue Einrichtung</translation>
    </message>
    <message>
        <source>Open home file</source>
        <translation>Einrichtungsdatei öffnen</translation>
    </message>
    <message>
        <source>Home files (*.json *.geojson);;All files (*)</source>
        <translation>Einrichtungsdateien (*.json *.geojson);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Saved to %1</source>
        <translation>In %1 gespeichert</translation>
    </message>
    <message>
        <source>Cannot save to the database</source>
        <translation>Speichern in der Datenbank nicht möglich</translation>
    </message>
    <message>
        <source>The home changed in the database</source>
        <translation>Die Einrichtung wurde in der Datenbank geändert</translation>
    </message>
    <message>
        <source>Your save was refused so that neither change is lost.</source>
        <translation>Ihr Speichern wurde abgelehnt, damit keine der beiden Änderungen verloren geht.</translation>
    </message>
    <message>
        <source>Save my edits as a copy in the database</source>
        <translation>Meine Änderungen als Kopie in der Datenbank speichern</translation>
    </message>
    <message>
        <source>Save my edits to a file…</source>
        <translation>Meine Änderungen in einer Datei speichern…</translation>
    </message>
    <message>
        <source>Reload and discard my edits</source>
        <translation>Neu laden und meine Änderungen verwerfen</translation>
    </message>
    <message>
        <source>Cannot save a copy</source>
        <translation>Die Kopie kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Your edits were saved as %1; the other workstation&apos;s version is unchanged.</source>
        <translation>Ihre Änderungen wurden als %1 gespeichert; die Fassung des anderen Arbeitsplatzes bleibt unverändert.</translation>
    </message>
    <message>
        <source>Cannot reload from the database</source>
        <translation>Neu laden aus der Datenbank nicht möglich</translation>
    </message>
    <message>
        <source>The home was not opened from a database.</source>
        <translation>Die Einrichtung wurde nicht aus einer Datenbank geöffnet.</translation>
    </message>
    <message>
        <source>Reloaded %1 from the database</source>
        <translation>%1 aus der Datenbank neu geladen</translation>
    </message>
    <message>
        <source>Save home file</source>
        <translation>Einrichtungsdatei speichern</translation>
    </message>
    <message>
        <source>Home files (*.json *.geojson)</source>
        <translation>Einrichtungsdateien (*.json *.geojson)</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>%1 has unsaved changes. Save them?</source>
        <translation>%1 hat ungespeicherte Änderungen. Speichern?</translation>
    </message>
    <message>
        <source>an untitled home</source>
        <translation>einer unbenannten Einrichtung</translation>
    </message>
    <message>
        <source>Recover unsaved changes?</source>
        <translation>Ungespeicherte Änderungen wiederherstellen?</translation>
    </message>
    <message>
        <source>M-USB Studio did not close properly. Changes to %1 were saved for recovery at %2. Open them?</source>
        <translation>M-USB Studio wurde nicht ordnungsgemäß beendet. Änderungen an %1 wurden am %2 zur Wiederherstellung gesichert. Sollen sie geöffnet werden?</translation>
    </message>
    <message>
        <source>Cannot recover</source>
        <translation>Wiederherstellen nicht möglich</translation>
    </message>
    <message>
        <source>The recovery file %1 cannot be read.</source>
        <translation>Die Wiederherstellungsdatei %1 kann nicht gelesen werden.</translation>
    </message>
    <message>
        <source>Open nav2 map</source>
        <translation>nav2-Karte öffnen</translation>
    </message>
    <message>
        <source>nav2 maps (*.yaml *.yml)</source>
        <translation>nav2-Karten (*.yaml *.yml)</translation>
    </message>
    <message>
        <source>Cannot open the map</source>
        <translation>Die Karte kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Cannot open the database: %1</source>
        <translation>Die Datenbank lässt sich nicht öffnen: %1</translation>
    </message>
    <message>
        <source>The database password is not remembered: the desktop&apos;s keychain cannot be reached (%1). It will be asked for again after a restart.</source>
        <translation>Das Datenbankpasswort wird nicht gespeichert: Der Schlüsselbund des Desktops ist nicht erreichbar (%1). Nach einem Neustart wird es erneut abgefragt.</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more</source>
        <translation>
            <numerusform>… und %n weiterer Fehler</numerusform>
            <numerusform>… und %n weitere Fehler</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::LevelBar</name>
    <message>
        <source>Show other levels faintly</source>
        <translation>Andere Etagen blass zeigen</translation>
    </message>
    <message>
        <source>Level:</source>
        <translation>Etage:</translation>
    </message>
    <message>
        <source>The level shown and edited (Page Up / Page Down)</source>
        <translation>Die gezeigte und bearbeitete Etage (Bild auf / Bild ab)</translation>
    </message>
    <message>
        <source>Draws the other levels&apos; rooms faintly under this one, to line up the walls</source>
        <translation>Zeigt die Räume der anderen Etagen blass unter dieser, um Wände auszurichten</translation>
    </message>
    <message numerus="yes">
        <source>%1 (%n problem(s))</source>
        <translation>
            <numerusform>%1 (%n Problem)</numerusform>
            <numerusform>%1 (%n Probleme)</numerusform>
        </translation>
    </message>
    <message>
        <source>%1, elevation %2 m</source>
        <translation>%1, Höhe %2 m</translation>
    </message>
</context>
<context>
    <name>musb::ui::LevelOverview</name>
    <message>
        <source>No plan to show yet: choose residents to find in the Search panel.</source>
        <translation>Noch kein Plan: Wählen Sie im Bereich „Suche“ die zu suchenden Bewohner:innen.</translation>
    </message>
    <message>
        <source>This home has one level: the canvas shows all of it.</source>
        <translation>Diese Einrichtung hat eine Etage: die Zeichenfläche zeigt sie ganz.</translation>
    </message>
    <message>
        <source>sought residents here: %1%</source>
        <translation>Gesuchte hier: %1 %</translation>
    </message>
</context>
<context>
    <name>musb::ui::LevelsPanel</name>
    <message>
        <source>Add level</source>
        <translation>Etage hinzufügen</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>Hoch</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>Runter</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>Wählen…</translation>
    </message>
    <message>
        <source>The robot may ride it</source>
        <translation>Der Roboter darf ihn benutzen</translation>
    </message>
    <message>
        <source>Levels (top floor first)</source>
        <translation>Etagen (oberste zuerst)</translation>
    </message>
    <message>
        <source>Adds a floor above the top one; draw its rooms once it is shown</source>
        <translation>Fügt über der obersten eine Etage hinzu; sobald sie gezeigt wird, ihre Räume zeichnen</translation>
    </message>
    <message>
        <source>Moves the level up the building</source>
        <translation>Verschiebt die Etage im Gebäude nach oben</translation>
    </message>
    <message>
        <source>Moves the level down the building</source>
        <translation>Verschiebt die Etage im Gebäude nach unten</translation>
    </message>
    <message>
        <source>Removes a level with nothing on it</source>
        <translation>Entfernt eine leere Etage</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Elevation</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <source>Map underlay</source>
        <translation>Hintergrundkarte</translation>
    </message>
    <message>
        <source>Lifts and stairs</source>
        <translation>Aufzüge und Treppen</translation>
    </message>
    <message>
        <source>Place lift</source>
        <translation>Aufzug platzieren</translation>
    </message>
    <message>
        <source>Place stairs</source>
        <translation>Treppe platzieren</translation>
    </message>
    <message>
        <source>Click the lift&apos;s door on each level in turn (Page Up / Page Down between them), then Enter</source>
        <translation>Die Aufzugstür auf jeder Etage nacheinander anklicken (dazwischen Bild auf / Bild ab), dann Eingabe</translation>
    </message>
    <message>
        <source>Click the stairs&apos; lower end, change level, click its upper end</source>
        <translation>Unteres Treppenende anklicken, Etage wechseln, oberes Ende anklicken</translation>
    </message>
    <message>
        <source>e.g. 10:00–10:30, 14:00–14:15</source>
        <translation>z. B. 10:00–10:30, 14:00–14:15</translation>
    </message>
    <message>
        <source>Mean wait</source>
        <translation>Mittlere Wartezeit</translation>
    </message>
    <message>
        <source>Doors</source>
        <translation>Türen</translation>
    </message>
    <message>
        <source>Ride per level</source>
        <translation>Fahrt je Etage</translation>
    </message>
    <message>
        <source>Per flight</source>
        <translation>Je Treppenlauf</translation>
    </message>
    <message>
        <source>Out of service</source>
        <translation>Außer Betrieb</translation>
    </message>
    <message>
        <source>%1 added: draw its rooms, then place a lift or stairs to join it.</source>
        <translation>%1 hinzugefügt: ihre Räume zeichnen, dann einen Aufzug oder eine Treppe zur Verbindung platzieren.</translation>
    </message>
    <message>
        <source>Only an empty level can be removed: delete its rooms, doors and stops first.</source>
        <translation>Nur eine leere Etage kann entfernt werden: zuerst ihre Räume, Durchgänge und Halte löschen.</translation>
    </message>
    <message>
        <source>Open nav2 map</source>
        <translation>nav2-Karte öffnen</translation>
    </message>
    <message>
        <source>nav2 maps (*.yaml *.yml)</source>
        <translation>nav2-Karten (*.yaml *.yml)</translation>
    </message>
    <message numerus="yes">
        <source>%1 — %n room(s)</source>
        <translation>
            <numerusform>%1 — %n Raum</numerusform>
            <numerusform>%1 — %n Räume</numerusform>
        </translation>
    </message>
    <message>
        <source>lift</source>
        <translation>Aufzug</translation>
    </message>
    <message>
        <source>stairs</source>
        <translation>Treppe</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>Out of service: give times as 10:00–10:30, separated by commas.</source>
        <translation>Außer Betrieb: Zeiten als 10:00–10:30 angeben, durch Kommas getrennt.</translation>
    </message>
</context>
<context>
    <name>musb::ui::MainWindow</name>
    <message>
        <source>x %1 m  y %2 m</source>
        <translation>x %1 m  y %2 m</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;New home</source>
        <translation>&amp;Neue Einrichtung</translation>
    </message>
    <message>
        <source>&amp;Open home file…</source>
        <translation>Einrichtungsdatei ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>Open the care home &amp;database</source>
        <translation>&amp;Datenbank der Einrichtung öffnen</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Save &amp;as home file…</source>
        <translation>Als Einrichtungsdatei speichern &amp;unter…</translation>
    </message>
    <message>
        <source>Open map &amp;underlay (nav2 map.yaml)…</source>
        <translation>&amp;Hintergrundkarte öffnen (nav2 map.yaml)…</translation>
    </message>
    <message>
        <source>Remove map underlay</source>
        <translation>Hintergrundkarte entfernen</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>Select &amp;all rooms</source>
        <translation>&amp;Alle Räume auswählen</translation>
    </message>
    <message>
        <source>&amp;Delete selection</source>
        <translation>Auswahl &amp;löschen</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Einstellungen…</translation>
    </message>
    <message>
        <source>The new language takes effect when the studio is started again.</source>
        <translation>Die neue Sprache gilt ab dem nächsten Start des Studios.</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Fit to floor</source>
        <translation>An &amp;Grundriss anpassen</translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation>&amp;Vergrößern</translation>
    </message>
    <message>
        <source>Zoom &amp;out</source>
        <translation>Ver&amp;kleinern</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Tools</source>
        <translation>Werkzeuge</translation>
    </message>
    <message>
        <source>&lt;opened&gt;</source>
        <translation>&lt;geöffnet&gt;</translation>
    </message>
    <message>
        <source>Properties</source>
        <translation>Eigenschaften</translation>
    </message>
    <message>
        <source>Room classes</source>
        <translation>Raumarten</translation>
    </message>
    <message>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <source>Residents</source>
        <translation>Bewohner:innen</translation>
    </message>
    <message>
        <source>Schedule</source>
        <translation>Tagesablauf</translation>
    </message>
    <message>
        <source>Problems</source>
        <translation>Probleme</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Suche</translation>
    </message>
    <message>
        <source>zoom %1 px/m</source>
        <translation>Zoom %1 px/m</translation>
    </message>
    <message>
        <source>snap: %1</source>
        <translation>Einrasten: %1</translation>
    </message>
    <message>
        <source>%1[*] — M-USB Studio</source>
        <translation>%1[*] — M-USB Studio</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Ansicht</translation>
    </message>
    <message>
        <source>Open from data&amp;base…</source>
        <translation>Aus Datenban&amp;k öffnen…</translation>
    </message>
    <message>
        <source>A SQLite file, or a PostgreSQL database that several workstations share</source>
        <translation>Eine SQLite-Datei oder eine PostgreSQL-Datenbank, die sich mehrere Arbeitsplätze teilen</translation>
    </message>
    <message>
        <source>&amp;Import schedules from calendars (.ics, .csv)…</source>
        <translation>Tagesabläufe aus Kalendern &amp;importieren (.ics, .csv)…</translation>
    </message>
    <message>
        <source>Import schedules</source>
        <translation>Tagesabläufe importieren</translation>
    </message>
    <message>
        <source>Calendars (*.ics *.csv);;All files (*)</source>
        <translation>Kalender (*.ics *.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>E&amp;xport schedules (.ics, .csv)…</source>
        <translation>Tagesabläufe e&amp;xportieren (.ics, .csv)…</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;Getting started</source>
        <translation>&amp;Erste Schritte</translation>
    </message>
    <message>
        <source>%1, seed %2</source>
        <translation>%1, Startwert %2</translation>
    </message>
    <message>
        <source>Level &amp;up</source>
        <translation>Etage &amp;hoch</translation>
    </message>
    <message>
        <source>Level &amp;down</source>
        <translation>Etage &amp;runter</translation>
    </message>
    <message>
        <source>Show &amp;other levels faintly</source>
        <translation>&amp;Andere Etagen blass zeigen</translation>
    </message>
    <message>
        <source>Levels</source>
        <translation>Etagen</translation>
    </message>
    <message>
        <source>Level: %1</source>
        <translation>Etage: %1</translation>
    </message>
    <message>
        <source>All levels</source>
        <translation>Alle Etagen</translation>
    </message>
    <message>
        <source>Seen…</source>
        <translation>Gesehen…</translation>
    </message>
    <message>
        <source>Record that staff saw a resident in this room</source>
        <translation>Erfassen, dass das Personal eine Bewohnerin oder einen Bewohner in diesem Raum gesehen hat</translation>
    </message>
</context>
<context>
    <name>musb::ui::MeasureTool</name>
    <message>
        <source>Measure distance</source>
        <translation>Entfernung messen</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>Distance: %1 (Δx %2 m, Δy %3 m)</source>
        <translation>Entfernung: %1 (Δx %2 m, Δy %3 m)</translation>
    </message>
</context>
<context>
    <name>musb::ui::PlanTimeline</name>
    <message>
        <source>%1–%2</source>
        <translation>%1–%2</translation>
    </message>
    <message>
        <source>drive %1 → %2, %3</source>
        <translation>Fahrt %1 → %2, %3</translation>
    </message>
    <message>
        <source>search %1, %2%3</source>
        <translation>Suche in %1, %2%3</translation>
    </message>
    <message>
        <source> (cut at the deadline)</source>
        <translation> (an der Frist abgeschnitten)</translation>
    </message>
    <message>
        <source>rest in %1, %2</source>
        <translation>Warten in %1, %2</translation>
    </message>
    <message>
        <source>No plan to show yet: choose residents to find in the Search panel.</source>
        <translation>Noch kein Plan: Wählen Sie im Bereich „Suche“ die zu suchenden Bewohner:innen.</translation>
    </message>
    <message>
        <source>%1 → %2, %3</source>
        <translation>%1 → %2, %3</translation>
    </message>
    <message>
        <source>%1 → %2</source>
        <translation>%1 → %2</translation>
    </message>
</context>
<context>
    <name>musb::ui::PlotsPanel</name>
    <message>
        <source>&amp;Weights of:</source>
        <translation>&amp;Gewichte von:</translation>
    </message>
    <message>
        <source>Whose likelihood weights (Eq. 10–11) the upper plot shows</source>
        <translation>Wessen Gewichte der Aufenthaltswahrscheinlichkeiten (Gl. 10–11) das obere Diagramm zeigt</translation>
    </message>
    <message>
        <source>Weights of the likelihoods (Eq. 10–11)</source>
        <translation>Gewichte der Aufenthaltswahrscheinlichkeiten (Gl. 10–11)</translation>
    </message>
    <message>
        <source>weight</source>
        <translation>Gewicht</translation>
    </message>
    <message>
        <source>Choose residents to find: their weights appear here.</source>
        <translation>Wählen Sie die zu suchenden Bewohner:innen: Ihre Gewichte erscheinen hier.</translation>
    </message>
    <message>
        <source>Priorities of the residents to find (Eq. 15–16); dotted: not available</source>
        <translation>Prioritäten der gesuchten Bewohner:innen (Gl. 15–16); gepunktet: nicht verfügbar</translation>
    </message>
    <message>
        <source>priority</source>
        <translation>Priorität</translation>
    </message>
    <message>
        <source>Plan from %1 to %2</source>
        <translation>Plan von %1 bis %2</translation>
    </message>
    <message>
        <source>No plan: %1</source>
        <translation>Kein Plan: %1</translation>
    </message>
    <message>
        <source>No plan yet.</source>
        <translation>Noch kein Plan.</translation>
    </message>
    <message>
        <source>No plan</source>
        <translation>Kein Plan</translation>
    </message>
    <message>
        <source>The weights w_k(t) of Eq. 10–11: schedule w_s, last seen w_lkr, learned w_l, environment w_env</source>
        <translation>Die Gewichte w_k(t) aus Gl. 10–11: Tagesablauf w_s, zuletzt gesehen w_lkr, gelernt w_l, Umgebung w_env</translation>
    </message>
    <message>
        <source>The priorities π_p(t) of Eq. 15–16</source>
        <translation>Die Prioritäten π_p(t) aus Gl. 15–16</translation>
    </message>
</context>
<context>
    <name>musb::ui::PolygonTool</name>
    <message>
        <source>Draw room polygon</source>
        <translation>Raum als Vieleck zeichnen</translation>
    </message>
    <message>
        <source>A room needs at least three corners.</source>
        <translation>Ein Raum braucht mindestens drei Ecken.</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>The first corner needs x, y: there is no corner yet to measure from.</source>
        <translation>Die erste Ecke braucht x, y: es gibt noch keine Ecke, von der aus gemessen werden kann.</translation>
    </message>
    <message>
        <source>Type x, y (metres), @dx, dy from the last corner, or length&lt;angle (degrees).</source>
        <translation>x, y (Meter) eingeben, @dx, dy ab der letzten Ecke oder Länge&lt;Winkel (Grad).</translation>
    </message>
    <message>
        <source>Next corner: %1</source>
        <translation>Nächste Ecke: %1</translation>
    </message>
    <message>
        <source>Next corner: %1 — Enter places it (x, y; @dx, dy; or length&lt;angle), Esc clears it.</source>
        <translation>Nächste Ecke: %1 — Eingabe setzt sie (x, y; @dx, dy; oder Länge&lt;Winkel), Esc löscht die Eingabe.</translation>
    </message>
    <message>
        <source>Click the first corner of the room, or type x, y and press Enter.</source>
        <translation>Auf die erste Ecke des Raums klicken oder x, y eingeben und Eingabe drücken.</translation>
    </message>
    <message numerus="yes">
        <source>%n corner(s). Click the first corner or press Enter to close, Backspace removes the last, Esc cancels; or type the next corner.</source>
        <translation>
            <numerusform>%n Ecke. Zum Schließen auf die erste Ecke klicken oder Eingabe drücken; Rücktaste entfernt die letzte, Esc bricht ab; oder die nächste Ecke eingeben.</numerusform>
            <numerusform>%n Ecken. Zum Schließen auf die erste Ecke klicken oder Eingabe drücken; Rücktaste entfernt die letzte, Esc bricht ab; oder die nächste Ecke eingeben.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>System default (%1)</source>
        <translation>Systemvorgabe (%1)</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Sprache:</translation>
    </message>
    <message>
        <source>A new language takes effect when the studio is started again. Dates and times follow the language&apos;s usual format.</source>
        <translation>Eine neue Sprache gilt ab dem nächsten Start des Studios. Datum und Uhrzeit erscheinen im üblichen Format der Sprache.</translation>
    </message>
</context>
<context>
    <name>musb::ui::PreviewActions</name>
    <message>
        <source>&amp;Preview</source>
        <translation>&amp;Vorschau</translation>
    </message>
    <message>
        <source>Preview</source>
        <translation>Vorschau</translation>
    </message>
    <message>
        <source>&amp;Show the plan on the floor</source>
        <translation>Plan auf dem Grundriss &amp;zeigen</translation>
    </message>
    <message>
        <source>Show or hide the heatmap, the planned path and the legend</source>
        <translation>Farbkarte, geplanten Weg und Legende ein- oder ausblenden</translation>
    </message>
    <message>
        <source>&amp;Heatmap</source>
        <translation>&amp;Farbkarte</translation>
    </message>
    <message>
        <source>What the rooms are coloured by (red high, white low)</source>
        <translation>Wonach die Räume eingefärbt sind (rot hoch, weiß niedrig)</translation>
    </message>
    <message>
        <source>Whose likelihood the heatmap shows</source>
        <translation>Wessen Aufenthaltswahrscheinlichkeit die Farbkarte zeigt</translation>
    </message>
    <message>
        <source>&amp;Play / pause</source>
        <translation>&amp;Abspielen / Pause</translation>
    </message>
    <message>
        <source>&amp;Export image (PNG, SVG, PDF)…</source>
        <translation>Bild &amp;exportieren (PNG, SVG, PDF)…</translation>
    </message>
    <message>
        <source>P&amp;rint…</source>
        <translation>&amp;Drucken…</translation>
    </message>
    <message>
        <source> Heatmap: </source>
        <translation> Farbkarte: </translation>
    </message>
    <message>
        <source>first to find</source>
        <translation>zuerst gesuchte Person</translation>
    </message>
    <message>
        <source>P&amp;lanner</source>
        <translation>P&amp;laner</translation>
    </message>
    <message>
        <source>This project&apos;s planner: it remembers where the robot looked in vain and where residents were just seen</source>
        <translation>Der Planer dieses Projekts: er merkt sich, wo der Roboter vergeblich gesucht hat und wo Bewohner:innen gerade gesehen wurden</translation>
    </message>
    <message>
        <source>The paper&apos;s M-USB, literal, for comparison</source>
        <translation>M-USB wörtlich nach dem Artikel, zum Vergleich</translation>
    </message>
    <message>
        <source>Which planner the preview shows: musb-belief (this project&apos;s) or musb (the paper&apos;s)</source>
        <translation>Welcher Planer die Vorschau zeigt: musb-belief (der dieses Projekts) oder musb (der des Artikels)</translation>
    </message>
    <message>
        <source> Planner: </source>
        <translation> Planer: </translation>
    </message>
    <message>
        <source>Nothing to export</source>
        <translation>Nichts zu exportieren</translation>
    </message>
    <message>
        <source>Choose the residents to find in the Search panel first.</source>
        <translation>Bitte zuerst im Bereich „Suche“ die zu suchenden Bewohner:innen wählen.</translation>
    </message>
    <message>
        <source>Export the preview</source>
        <translation>Vorschau exportieren</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation>PNG-Bild (*.png);;SVG-Zeichnung (*.svg);;PDF-Dokument (*.pdf)</translation>
    </message>
    <message>
        <source>Cannot export %1</source>
        <translation>%1 kann nicht exportiert werden</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 exportiert</translation>
    </message>
    <message>
        <source>Nothing to print</source>
        <translation>Nichts zu drucken</translation>
    </message>
    <message>
        <source>Cannot print</source>
        <translation>Drucken nicht möglich</translation>
    </message>
    <message>
        <source>The printer could not be opened.</source>
        <translation>Der Drucker konnte nicht geöffnet werden.</translation>
    </message>
    <message>
        <source>&amp;Follow the robot&apos;s level</source>
        <translation>Der Etage des Roboters &amp;folgen</translation>
    </message>
    <message>
        <source>On several floors: scrubbing, playing or a click in the timeline shows the level the robot is on</source>
        <translation>Bei mehreren Etagen: Schieben, Abspielen oder ein Klick in die Zeitleiste zeigt die Etage, auf der der Roboter ist</translation>
    </message>
</context>
<context>
    <name>musb::ui::PreviewOverlay</name>
    <message>
        <source>planning…</source>
        <translation>wird geplant…</translation>
    </message>
    <message>
        <source>Simulation shown (%1): the planned path is hidden until you close the Simulation panel.</source>
        <translation>Simulation eingeblendet (%1): Der geplante Weg bleibt ausgeblendet, bis Sie den Bereich „Simulation“ schließen.</translation>
    </message>
</context>
<context>
    <name>musb::ui::PreviewWorker</name>
    <message>
        <source>no plan: the home has faults (see Problems)</source>
        <translation>kein Plan: die Einrichtung enthält Fehler (siehe „Probleme“)</translation>
    </message>
    <message>
        <source>choose the residents to find</source>
        <translation>Wählen Sie die zu suchenden Bewohner:innen</translation>
    </message>
</context>
<context>
    <name>musb::ui::ProblemsPanel</name>
    <message>
        <source>Severity</source>
        <translation>Schweregrad</translation>
    </message>
    <message>
        <source>Feature</source>
        <translation>Element</translation>
    </message>
    <message>
        <source>Problem</source>
        <translation>Problem</translation>
    </message>
    <message>
        <source>error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>Warnung</translation>
    </message>
    <message>
        <source>No problems (checked in %1 ms).</source>
        <translation>Keine Probleme (geprüft in %1 ms).</translation>
    </message>
    <message numerus="yes">
        <source>%n error(s), </source>
        <translation>
            <numerusform>%n Fehler, </numerusform>
            <numerusform>%n Fehler, </numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n Warnung</numerusform>
            <numerusform>%n Warnungen</numerusform>
        </translation>
    </message>
    <message>
        <source> (checked in %1 ms)</source>
        <translation> (geprüft in %1 ms)</translation>
    </message>
    <message>
        <source>%1 (lift %2)</source>
        <translation>%1 (Aufzug %2)</translation>
    </message>
    <message>
        <source>%1 (stairs %2)</source>
        <translation>%1 (Treppe %2)</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
</context>
<context>
    <name>musb::ui::PropertiesPanel</name>
    <message>
        <source>Select a room or a doorway to see and edit its properties.</source>
        <translation>Wählen Sie einen Raum oder Durchgang, um seine Eigenschaften zu sehen und zu bearbeiten.</translation>
    </message>
    <message>
        <source>The robot may enter</source>
        <translation>Der Roboter darf hinein</translation>
    </message>
    <message>
        <source>e.g. 22:00-24:00, 00:00-07:00</source>
        <translation>z. B. 22:00-24:00, 00:00-07:00</translation>
    </message>
    <message>
        <source>Times the robot must not enter, rest or search here (SPEC §3)</source>
        <translation>Zeiten, in denen der Roboter hier weder hineinfahren, warten noch suchen darf (SPEC §3)</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>Kennung</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Class</source>
        <translation>Raumart</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>Fläche</translation>
    </message>
    <message>
        <source>Private room of</source>
        <translation>Privatzimmer von</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>Robot quiet times</source>
        <translation>Ruhezeiten für den Roboter</translation>
    </message>
    <message>
        <source>Vertices</source>
        <translation>Eckpunkte</translation>
    </message>
    <message>
        <source>Rename room</source>
        <translation>Raum umbenennen</translation>
    </message>
    <message>
        <source>Change room class</source>
        <translation>Raumart ändern</translation>
    </message>
    <message>
        <source>Allow the robot in</source>
        <translation>Roboter hineinlassen</translation>
    </message>
    <message>
        <source>Bar the robot from</source>
        <translation>Roboter aussperren</translation>
    </message>
    <message>
        <source>Quiet times are HH:MM-HH:MM with the start before the end, separated by commas.</source>
        <translation>Ruhezeiten haben die Form HH:MM-HH:MM, Beginn vor Ende, durch Kommas getrennt.</translation>
    </message>
    <message>
        <source>Change robot quiet times</source>
        <translation>Ruhezeiten für den Roboter ändern</translation>
    </message>
    <message>
        <source>Closed to the robot</source>
        <translation>Für den Roboter gesperrt</translation>
    </message>
    <message>
        <source>Between</source>
        <translation>Zwischen</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Breite</translation>
    </message>
    <message>
        <source>Ends</source>
        <translation>Endpunkte</translation>
    </message>
    <message>
        <source>The id %1 is taken by another feature.</source>
        <translation>Die Kennung %1 ist bereits an ein anderes Element vergeben.</translation>
    </message>
    <message>
        <source>Rename doorway</source>
        <translation>Durchgang umbenennen</translation>
    </message>
    <message>
        <source>Close doorway</source>
        <translation>Durchgang schließen</translation>
    </message>
    <message>
        <source>Open doorway</source>
        <translation>Durchgang öffnen</translation>
    </message>
    <message numerus="yes">
        <source>%n features selected.</source>
        <translation>
            <numerusform>%n Element ausgewählt.</numerusform>
            <numerusform>%n Elemente ausgewählt.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 (unknown class)</source>
        <translation>%1 (unbekannte Raumart)</translation>
    </message>
    <message>
        <source>%1 m²</source>
        <translation>%1 m²</translation>
    </message>
    <message>
        <source>(nobody)</source>
        <translation>(niemand)</translation>
    </message>
    <message>
        <source>%1 and %2</source>
        <translation>%1 und %2</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>Coordinates are numbers in metres.</source>
        <translation>Koordinaten sind Zahlen in Metern.</translation>
    </message>
    <message>
        <source>Edit doorway ends</source>
        <translation>Endpunkte des Durchgangs bearbeiten</translation>
    </message>
    <message>
        <source>Assign private room %1</source>
        <translation>Privatzimmer %1 zuweisen</translation>
    </message>
    <message>
        <source>Change private room</source>
        <translation>Privatzimmer ändern</translation>
    </message>
    <message>
        <source>Type a corner&apos;s coordinates: the corners neighbouring rooms share and the doorways on its walls follow, as when dragging it</source>
        <translation>Koordinaten einer Ecke eingeben: gemeinsame Ecken der Nachbarräume und die Durchgänge auf ihren Wänden folgen wie beim Ziehen</translation>
    </message>
    <message>
        <source>Insert vertex</source>
        <translation>Eckpunkt einfügen</translation>
    </message>
    <message>
        <source>A new corner in the middle of the selected corner&apos;s wall (in both rooms of a shared wall)</source>
        <translation>Eine neue Ecke in der Mitte der Wand der ausgewählten Ecke (bei einer gemeinsamen Wand in beiden Räumen)</translation>
    </message>
    <message>
        <source>Remove vertex</source>
        <translation>Eckpunkt entfernen</translation>
    </message>
    <message>
        <source>Removes the selected corner (and the neighbouring room&apos;s corner on it)</source>
        <translation>Entfernt die ausgewählte Ecke (und die Ecke des Nachbarraums an derselben Stelle)</translation>
    </message>
    <message>
        <source>%1 would keep fewer than three corners: delete the room instead.</source>
        <translation>%1 hätte weniger als drei Ecken: löschen Sie stattdessen den Raum.</translation>
    </message>
</context>
<context>
    <name>musb::ui::RectangleTool</name>
    <message>
        <source>Draw rectangular room</source>
        <translation>Rechteckigen Raum zeichnen</translation>
    </message>
    <message>
        <source>%1 × %2 m</source>
        <translation>%1 × %2 m</translation>
    </message>
</context>
<context>
    <name>musb::ui::ResidentsPanel</name>
    <message>
        <source> m/s</source>
        <translation> m/s</translation>
    </message>
    <message>
        <source>Pick on floor</source>
        <translation>Auf Grundriss wählen</translation>
    </message>
    <message>
        <source>Then click the resident&apos;s room on the floor</source>
        <translation>Danach auf dem Grundriss das Zimmer der Bewohner:in anklicken</translation>
    </message>
    <message>
        <source>From</source>
        <translation>Von</translation>
    </message>
    <message>
        <source>To</source>
        <translation>Bis</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>Grund</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Hinzufügen</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Add absence</source>
        <translation>Abwesenheit hinzufügen</translation>
    </message>
    <message>
        <source>Remove absence</source>
        <translation>Abwesenheit entfernen</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>Kennung</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Gehgeschwindigkeit</translation>
    </message>
    <message>
        <source>Private room</source>
        <translation>Privatzimmer</translation>
    </message>
    <message>
        <source>Rename resident</source>
        <translation>Bewohner:in umbenennen</translation>
    </message>
    <message>
        <source>Resident ids are unique and not empty.</source>
        <translation>Kennungen von Bewohner:innen sind eindeutig und nicht leer.</translation>
    </message>
    <message>
        <source>Change resident id</source>
        <translation>Kennung der Bewohner:in ändern</translation>
    </message>
    <message>
        <source>Change walking speed</source>
        <translation>Gehgeschwindigkeit ändern</translation>
    </message>
    <message>
        <source>Change private room</source>
        <translation>Privatzimmer ändern</translation>
    </message>
    <message>
        <source>away</source>
        <translation>abwesend</translation>
    </message>
    <message>
        <source>no room</source>
        <translation>kein Zimmer</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keins)</translation>
    </message>
    <message>
        <source>Change absences</source>
        <translation>Abwesenheiten ändern</translation>
    </message>
    <message>
        <source>New resident</source>
        <translation>Neue:r Bewohner:in</translation>
    </message>
    <message>
        <source>A new resident, in a free private room (or a new one beside the floor)</source>
        <translation>Eine neue Bewohner:in, in einem freien Privatzimmer (oder einem neuen neben dem Grundriss)</translation>
    </message>
    <message>
        <source>%1 is not a private room. Pick a private room, or make it one under Properties → Class.</source>
        <translation>%1 ist kein Privatzimmer. Wählen Sie ein Privatzimmer, oder machen Sie den Raum unter Eigenschaften → Raumart zu einem.</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>%1 (%2&apos;s)</source>
        <translation>%1 (von %2)</translation>
    </message>
    <message>
        <source>New private room beside the floor</source>
        <translation>Neues Privatzimmer neben dem Grundriss</translation>
    </message>
    <message>
        <source>Private room %1</source>
        <translation>Privatzimmer %1</translation>
    </message>
    <message>
        <source>The home has no private room class: mark one class private under Room classes.</source>
        <translation>Die Einrichtung hat keine Raumart für Privatzimmer: Markieren Sie unter „Raumarten“ eine Raumart als privat.</translation>
    </message>
    <message>
        <source>Give %1 a new private room</source>
        <translation>%1 ein neues Privatzimmer geben</translation>
    </message>
    <message>
        <source>%1 was added beside the floor: move it into place and give it a doorway.</source>
        <translation>%1 wurde neben dem Grundriss angelegt: Verschieben Sie den Raum an seinen Platz und geben Sie ihm einen Durchgang.</translation>
    </message>
    <message>
        <source>The new resident has the free private room %1; choose another under Private room.</source>
        <translation>Die neue Bewohner:in hat das freie Privatzimmer %1 erhalten; ein anderes können Sie unter „Privatzimmer“ wählen.</translation>
    </message>
    <message>
        <source>Add resident with a new private room</source>
        <translation>Bewohner:in mit neuem Privatzimmer hinzufügen</translation>
    </message>
    <message>
        <source>No private room was free: %1 was added beside the floor. Move it into place and give it a doorway.</source>
        <translation>Kein Privatzimmer war frei: %1 wurde neben dem Grundriss angelegt. Verschieben Sie den Raum an seinen Platz und geben Sie ihm einen Durchgang.</translation>
    </message>
    <message>
        <source>Can use stairs</source>
        <translation>Kann Treppen gehen</translation>
    </message>
    <message>
        <source>Off: this resident changes floors by lift only</source>
        <translation>Aus: diese Person wechselt die Etage nur mit dem Aufzug</translation>
    </message>
    <message>
        <source>Change stairs use</source>
        <translation>Treppennutzung ändern</translation>
    </message>
    <message>
        <source>Absences run from a date to a date, written YYYY-MM-DD.</source>
        <translation>Abwesenheiten reichen von einem Datum bis zu einem Datum, geschrieben JJJJ-MM-TT.</translation>
    </message>
    <message>
        <source>The absence now ends on %1: its end moved with its start, keeping its length.</source>
        <translation>Die Abwesenheit endet jetzt am %1: Ihr Ende wurde mit dem Beginn verschoben, die Dauer bleibt gleich.</translation>
    </message>
    <message>
        <source>An absence cannot end before it starts: %1 is before %2. The dates were put back.</source>
        <translation>Eine Abwesenheit kann nicht vor ihrem Beginn enden: %1 liegt vor %2. Die Daten wurden zurückgesetzt.</translation>
    </message>
</context>
<context>
    <name>musb::ui::RobotDock</name>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
</context>
<context>
    <name>musb::ui::RobotLinkSettings</name>
    <message>
        <source>the robot&apos;s URL must be ws://HOST:PORT or wss://HOST:PORT</source>
        <translation>die URL des Roboters muss ws://HOST:PORT oder wss://HOST:PORT sein</translation>
    </message>
</context>
<context>
    <name>musb::ui::RobotPanel</name>
    <message>
        <source>Disconnected</source>
        <translation>Getrennt</translation>
    </message>
    <message>
        <source>Messages</source>
        <translation>Meldungen</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>&amp;URL</source>
        <translation>&amp;URL</translation>
    </message>
    <message>
        <source>Off (M-USB plan only)</source>
        <translation>Aus (nur M-USB-Plan)</translation>
    </message>
    <message>
        <source>Humble / Jazzy goal</source>
        <translation>Ziel für Humble / Jazzy</translation>
    </message>
    <message>
        <source>Kilted and later goal</source>
        <translation>Ziel für Kilted und neuer</translation>
    </message>
    <message>
        <source>Also send nav2&apos;s navigate_through_poses goal, in this release&apos;s layout</source>
        <translation>Zusätzlich das navigate_through_poses-Ziel von nav2 senden, im Format dieser Version</translation>
    </message>
    <message>
        <source>nav&amp;2</source>
        <translation>nav&amp;2</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>&amp;Token</source>
        <translation>&amp;Token</translation>
    </message>
    <message>
        <source>the system&apos;s CAs</source>
        <translation>die Zertifizierungsstellen des Systems</translation>
    </message>
    <message>
        <source>CA certificates</source>
        <translation>CA-Zertifikate</translation>
    </message>
    <message>
        <source>PEM files (*.pem *.crt);;All files (*)</source>
        <translation>PEM-Dateien (*.pem *.crt);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>CA file</source>
        <translation>CA-Datei</translation>
    </message>
    <message>
        <source>Forget</source>
        <translation>Vergessen</translation>
    </message>
    <message>
        <source>Pinned</source>
        <translation>Fixiert</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Accept this certificate</source>
        <translation>Dieses Zertifikat annehmen</translation>
    </message>
    <message>
        <source>Reject</source>
        <translation>Ablehnen</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Suche</translation>
    </message>
    <message>
        <source>&amp;Dispatch</source>
        <translation>&amp;Auftrag senden</translation>
    </message>
    <message>
        <source>&amp;Cancel search</source>
        <translation>Suche a&amp;bbrechen</translation>
    </message>
    <message>
        <source>&amp;Replan now</source>
        <translation>Jetzt &amp;neu planen</translation>
    </message>
    <message>
        <source>Cannot connect: %1.</source>
        <translation>Verbindung nicht möglich: %1.</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Verbinde mit %1…</translation>
    </message>
    <message>
        <source>Ready: connected to %1</source>
        <translation>Bereit: verbunden mit %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;The robot&apos;s certificate is not trusted.&lt;/b&gt; Accept it only if this SHA-256 fingerprint is the one shown on the robot:&lt;br&gt;&lt;tt&gt;%1&lt;/tt&gt;</source>
        <translation>&lt;b&gt;Dem Zertifikat des Roboters wird nicht vertraut.&lt;/b&gt; Nehmen Sie es nur an, wenn dieser SHA-256-Fingerabdruck mit dem am Roboter angezeigten übereinstimmt:&lt;br&gt;&lt;tt&gt;%1&lt;/tt&gt;</translation>
    </message>
    <message>
        <source>Failed: the robot&apos;s certificate is not trusted (see below).</source>
        <translation>Fehlgeschlagen: dem Zertifikat des Roboters wird nicht vertraut (siehe unten).</translation>
    </message>
    <message>
        <source>Failed — HTTP 401: the robot refused the token. Check the token and connect again.</source>
        <translation>Fehlgeschlagen — HTTP 401: der Roboter hat das Token abgelehnt. Token prüfen und erneut verbinden.</translation>
    </message>
    <message>
        <source>Disconnected: %1 — retrying in %2 s</source>
        <translation>Getrennt: %1 — neuer Versuch in %2 s</translation>
    </message>
    <message>
        <source>Disconnected: %1</source>
        <translation>Getrennt: %1</translation>
    </message>
    <message>
        <source>accepted the certificate %1 for %2</source>
        <translation>Zertifikat %1 für %2 angenommen</translation>
    </message>
    <message>
        <source>Not connected: the robot&apos;s certificate was rejected.</source>
        <translation>Nicht verbunden: das Zertifikat des Roboters wurde abgelehnt.</translation>
    </message>
    <message>
        <source>No query previewed yet: ask for a search in the search panel.</source>
        <translation>Noch keine Suchanfrage in der Vorschau: Legen Sie im Bereich „Suche“ eine Suche an.</translation>
    </message>
    <message>
        <source>Find &lt;b&gt;%1&lt;/b&gt; from %2 to %3, starting in %4 (%5).</source>
        <translation>Suche &lt;b&gt;%1&lt;/b&gt; von %2 bis %3, Start in %4 (%5).</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#b01c1c&apos;&gt;No plan: %1&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#b01c1c&apos;&gt;Kein Plan: %1&lt;/span&gt;</translation>
    </message>
    <message>
        <source>the planner failed</source>
        <translation>die Planung ist fehlgeschlagen</translation>
    </message>
    <message>
        <source>nothing to dispatch: the preview has no plan for the query</source>
        <translation>nichts zu senden: die Vorschau hat keinen Plan für die Suchanfrage</translation>
    </message>
    <message>
        <source>replaced by a new search</source>
        <translation>durch eine neue Suche ersetzt</translation>
    </message>
    <message>
        <source>plan %1 sent again after reconnecting</source>
        <translation>Plan %1 nach erneuter Verbindung noch einmal gesendet</translation>
    </message>
    <message numerus="yes">
        <source>Searching for %n resident(s)…</source>
        <translation>
            <numerusform>Suche nach %n Bewohner:in…</numerusform>
            <numerusform>Suche nach %n Bewohner:innen…</numerusform>
        </translation>
    </message>
    <message>
        <source>cannot plan the search: %1</source>
        <translation>die Suche kann nicht geplant werden: %1</translation>
    </message>
    <message>
        <source>Not dispatched: %1</source>
        <translation>Nicht gesendet: %1</translation>
    </message>
    <message>
        <source>cancelled by the user</source>
        <translation>vom Benutzer abgebrochen</translation>
    </message>
    <message>
        <source>the database %1 holds no home named &quot;%2&quot;: detections and plans are not kept</source>
        <translation>die Datenbank %1 enthält keine Einrichtung namens „%2“: Sichtungen und Pläne werden nicht gespeichert</translation>
    </message>
    <message>
        <source>detections and plans are kept in %1</source>
        <translation>Sichtungen und Pläne werden in %1 gespeichert</translation>
    </message>
    <message>
        <source>cannot open the database, detections are not kept: %1</source>
        <translation>die Datenbank kann nicht geöffnet werden, Sichtungen werden nicht gespeichert: %1</translation>
    </message>
    <message numerus="yes">
        <source>replanned for the %n resident(s) left: plan %1</source>
        <translation>
            <numerusform>neu geplant für die verbleibende %n Bewohner:in: Plan %1</numerusform>
            <numerusform>neu geplant für die verbleibenden %n Bewohner:innen: Plan %1</numerusform>
        </translation>
    </message>
    <message>
        <source> · robot&apos;s clock %1</source>
        <translation> · Uhr des Roboters %1</translation>
    </message>
    <message>
        <source>Found %1 of %2: %3 in %4 at %5.</source>
        <translation>%1 von %2 gefunden: %3 in %4 um %5.</translation>
    </message>
    <message numerus="yes">
        <source>Found %1. The robot keeps to its plan until you replan for the %n remaining.</source>
        <translation>
            <numerusform>%1 gefunden. Der Roboter bleibt bei seinem Plan, bis Sie für die verbleibende %n Person neu planen.</numerusform>
            <numerusform>%1 gefunden. Der Roboter bleibt bei seinem Plan, bis Sie für die verbleibenden %n Personen neu planen.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;Search ended at %1: %2.&lt;/b&gt; Found %3, not found %4 (%n plan(s) sent).</source>
        <translation>
            <numerusform>&lt;b&gt;Suche um %1 beendet: %2.&lt;/b&gt; Gefunden: %3, nicht gefunden: %4 (%n Plan gesendet).</numerusform>
            <numerusform>&lt;b&gt;Suche um %1 beendet: %2.&lt;/b&gt; Gefunden: %3, nicht gefunden: %4 (%n Pläne gesendet).</numerusform>
        </translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
    <message>
        <source>&lt;tt&gt;%1…%2&lt;/tt&gt;</source>
        <translation>&lt;tt&gt;%1…%2&lt;/tt&gt;</translation>
    </message>
    <message>
        <source>ws://HOST:9090 or wss://HOST:9090</source>
        <translation>ws://HOST:9090 oder wss://HOST:9090</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>The robot did not carry out plan %1: %2. Planning again from where it is.</source>
        <translation>Der Roboter hat Plan %1 nicht ausgeführt: %2. Es wird neu geplant, von seinem jetzigen Standort aus.</translation>
    </message>
    <message numerus="yes">
        <source>%1 of %n waypoint(s)</source>
        <translation>
            <numerusform>%1 von %n Wegpunkt</numerusform>
            <numerusform>%1 von %n Wegpunkten</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 of %n room(s) searched</source>
        <translation>
            <numerusform>%1 von %n Raum durchsucht</numerusform>
            <numerusform>%1 von %n Räumen durchsucht</numerusform>
        </translation>
    </message>
    <message>
        <source>The robot could not carry out the search: the staff take over.</source>
        <translation>Der Roboter konnte die Suche nicht ausführen: das Personal übernimmt.</translation>
    </message>
    <message>
        <source>the home is not in a database: detections and plans are not kept</source>
        <translation>die Einrichtung liegt in keiner Datenbank: Sichtungen und Pläne werden nicht gespeichert</translation>
    </message>
    <message>
        <source>the robot is on %1</source>
        <translation>der Roboter ist im %1</translation>
    </message>
    <message>
        <source>Found %1 of %2</source>
        <translation>%1 von %2 gefunden</translation>
    </message>
    <message numerus="yes">
        <source> · %n min left</source>
        <translation>
            <numerusform> · noch %n Minute</numerusform>
            <numerusform> · noch %n Minuten</numerusform>
        </translation>
    </message>
    <message>
        <source> · this plan: %1</source>
        <translation> · dieser Plan: %1</translation>
    </message>
    <message>
        <source> · on %1</source>
        <translation> · im %1</translation>
    </message>
    <message>
        <source>Search over: %1</source>
        <translation>Suche beendet: %1</translation>
    </message>
    <message>
        <source>waiting for %1 at %2, %3 s</source>
        <translation>wartet auf %1 im %2, %3 s</translation>
    </message>
    <message>
        <source>boarding %1</source>
        <translation>steigt in %1 ein</translation>
    </message>
    <message>
        <source>riding %1 to %2</source>
        <translation>fährt mit %1 ins %2</translation>
    </message>
    <message>
        <source>loading the map of %1</source>
        <translation>lädt die Karte des %1</translation>
    </message>
    <message>
        <source>%1 takes the robot back to %2</source>
        <translation>%1 bringt den Roboter zurück ins %2</translation>
    </message>
    <message>
        <source>As soon as the robot finds someone, plan anew for those still missing; off, the panel asks first</source>
        <translation>Sobald der Roboter jemanden findet, für die noch Gesuchten neu planen; aus: erst nach Rückfrage</translation>
    </message>
    <message>
        <source>Replan &amp;automatically</source>
        <translation>&amp;Automatisch neu planen</translation>
    </message>
    <message>
        <source>The robot&apos;s token was moved from the settings file, where it was in plain text, to the desktop&apos;s keychain.</source>
        <translation>Das Token des Roboters stand im Klartext in der Einstellungsdatei; es liegt jetzt im Schlüsselbund des Desktops.</translation>
    </message>
    <message>
        <source>The robot&apos;s token was in the settings file in plain text and is no longer stored there. The desktop&apos;s keychain cannot be reached (%1), so the token is kept only until the studio closes; type it again after a restart.</source>
        <translation>Das Token des Roboters stand im Klartext in der Einstellungsdatei und wird dort nicht mehr gespeichert. Der Schlüsselbund des Desktops ist nicht erreichbar (%1), daher bleibt das Token nur bis zum Schließen des Studios erhalten; geben Sie es nach einem Neustart erneut ein.</translation>
    </message>
    <message>
        <source>Not remembered: the desktop&apos;s keychain cannot be reached (%1). The token is kept only until the studio closes.</source>
        <translation>Nicht gespeichert: Der Schlüsselbund des Desktops ist nicht erreichbar (%1). Das Token bleibt nur bis zum Schließen des Studios erhalten.</translation>
    </message>
</context>
<context>
    <name>musb::ui::RobotPoseItem</name>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>Robot (last seen)</source>
        <translation>Roboter (zuletzt gesehen)</translation>
    </message>
</context>
<context>
    <name>musb::ui::RoomClassesPanel</name>
    <message>
        <source>Id</source>
        <translation>Kennung</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Colour</source>
        <translation>Farbe</translation>
    </message>
    <message>
        <source>Weight</source>
        <translation>Gewicht</translation>
    </message>
    <message>
        <source>Private</source>
        <translation>Privat</translation>
    </message>
    <message>
        <source>Normalised</source>
        <translation>Normiert</translation>
    </message>
    <message>
        <source>Rooms</source>
        <translation>Räume</translation>
    </message>
    <message>
        <source>Spare-time weight of a resident&apos;s own room (Eq. 8)</source>
        <translation>Freizeitgewicht des eigenen Zimmers einer Bewohner:in (Gl. 8)</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Hinzufügen</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Own room weight</source>
        <translation>Gewicht des eigenen Zimmers</translation>
    </message>
    <message>
        <source>Change own room weight</source>
        <translation>Gewicht des eigenen Zimmers ändern</translation>
    </message>
    <message>
        <source>Double-click to choose a colour</source>
        <translation>Doppelklick, um eine Farbe zu wählen</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>p_C normalised over the classes present on the floor (Eq. 8)</source>
        <translation>p_C, normiert über die auf dem Grundriss vorhandenen Raumarten (Gl. 8)</translation>
    </message>
    <message>
        <source>   (normalised %1)</source>
        <translation>   (normiert %1)</translation>
    </message>
    <message>
        <source>A spare-time weight is a number of at least 0.</source>
        <translation>Ein Freizeitgewicht ist eine Zahl ab 0.</translation>
    </message>
    <message>
        <source>Change room class %1</source>
        <translation>Raumart %1 ändern</translation>
    </message>
    <message>
        <source>Colour of %1</source>
        <translation>Farbe von %1</translation>
    </message>
    <message>
        <source>Recolour room class</source>
        <translation>Raumart umfärben</translation>
    </message>
    <message>
        <source>New class</source>
        <translation>Neue Raumart</translation>
    </message>
    <message>
        <source>Add room class</source>
        <translation>Raumart hinzufügen</translation>
    </message>
    <message numerus="yes">
        <source>%1 is still used by %n room(s) (%2): give them another class first.</source>
        <translation>
            <numerusform>%1 wird noch von %n Raum verwendet (%2): Geben Sie ihm zuerst eine andere Raumart.</numerusform>
            <numerusform>%1 wird noch von %n Räumen verwendet (%2): Geben Sie ihnen zuerst eine andere Raumart.</numerusform>
        </translation>
    </message>
    <message>
        <source>Remove room class %1</source>
        <translation>Raumart %1 entfernen</translation>
    </message>
</context>
<context>
    <name>musb::ui::ScheduleEditor</name>
    <message>
        <source>Start</source>
        <translation>Beginn</translation>
    </message>
    <message>
        <source>End</source>
        <translation>Ende</translation>
    </message>
    <message>
        <source>Title</source>
        <translation>Titel</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Raum</translation>
    </message>
    <message>
        <source>Available</source>
        <translation>Verfügbar</translation>
    </message>
    <message>
        <source>Recurs</source>
        <translation>Wiederholung</translation>
    </message>
    <message>
        <source>Add…</source>
        <translation>Hinzufügen…</translation>
    </message>
    <message>
        <source>Edit…</source>
        <translation>Bearbeiten…</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Copy to residents…</source>
        <translation>An andere kopieren…</translation>
    </message>
    <message>
        <source>Copy the selected items to other residents (meals for everyone at once)</source>
        <translation>Die ausgewählten Termine zu anderen Bewohner:innen kopieren (z. B. Mahlzeiten für alle auf einmal)</translation>
    </message>
    <message>
        <source>Date:</source>
        <translation>Datum:</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; (%2)</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; (%2)</translation>
    </message>
    <message>
        <source>No resident chosen</source>
        <translation>Keine Bewohner:in gewählt</translation>
    </message>
    <message>
        <source>Double-click to change</source>
        <translation>Doppelklick zum Ändern</translation>
    </message>
    <message>
        <source>Times are HH:MM.</source>
        <translation>Zeiten haben die Form HH:MM.</translation>
    </message>
    <message>
        <source>There is no room %1.</source>
        <translation>Es gibt keinen Raum %1.</translation>
    </message>
    <message>
        <source>Refused: %1.</source>
        <translation>Abgelehnt: %1.</translation>
    </message>
    <message>
        <source>Choose a resident first.</source>
        <translation>Bitte zuerst eine Bewohner:in wählen.</translation>
    </message>
    <message>
        <source>Appointment</source>
        <translation>Termin</translation>
    </message>
    <message>
        <source>%1 for %2: %3</source>
        <translation>%1 für %2: %3</translation>
    </message>
    <message numerus="yes">
        <source>Copy %n appointment(s) to other residents</source>
        <translation>
            <numerusform>%n Termin zu anderen Bewohner:innen kopieren</numerusform>
            <numerusform>%n Termine zu anderen Bewohner:innen kopieren</numerusform>
        </translation>
    </message>
    <message>
        <source>Not copied: %1</source>
        <translation>Nicht kopiert: %1</translation>
    </message>
    <message>
        <source>Select the items to copy in the table first.</source>
        <translation>Bitte zuerst die zu kopierenden Termine in der Tabelle auswählen.</translation>
    </message>
    <message numerus="yes">
        <source>Copy %n item(s) to</source>
        <translation>
            <numerusform>%n Termin kopieren zu</numerusform>
            <numerusform>%n Termine kopieren zu</numerusform>
        </translation>
    </message>
    <message>
        <source>Everyone</source>
        <translation>Alle</translation>
    </message>
    <message>
        <source>Remove 1 appointment</source>
        <translation>1 Termin entfernen</translation>
    </message>
    <message numerus="yes">
        <source>Remove %n appointments</source>
        <translation>
            <numerusform>%n Termin entfernen</numerusform>
            <numerusform>%n Termine entfernen</numerusform>
        </translation>
    </message>
    <message>
        <source>may be disturbed</source>
        <translation>darf gestört werden</translation>
    </message>
    <message>
        <source>not to be disturbed</source>
        <translation>nicht stören</translation>
    </message>
</context>
<context>
    <name>musb::ui::ScheduleImportDialog</name>
    <message>
        <source>Calendar name</source>
        <translation>Name im Kalender</translation>
    </message>
    <message>
        <source>Events</source>
        <translation>Einträge</translation>
    </message>
    <message>
        <source>First event</source>
        <translation>Erster Eintrag</translation>
    </message>
    <message>
        <source>Resident</source>
        <translation>Bewohner:in</translation>
    </message>
    <message>
        <source>Location</source>
        <translation>Ort</translation>
    </message>
    <message>
        <source>Region</source>
        <translation>Bereich</translation>
    </message>
    <message>
        <source>Import schedules from calendars</source>
        <translation>Tagesabläufe aus Kalendern importieren</translation>
    </message>
    <message>
        <source>&amp;Add files…</source>
        <translation>Dateien &amp;hinzufügen…</translation>
    </message>
    <message>
        <source> days</source>
        <translation> Tage</translation>
    </message>
    <message>
        <source>for</source>
        <translation>für</translation>
    </message>
    <message>
        <source>Files:</source>
        <translation>Dateien:</translation>
    </message>
    <message>
        <source>Dates covered:</source>
        <translation>Zeitraum:</translation>
    </message>
    <message>
        <source>Home&apos;s time zone:</source>
        <translation>Zeitzone der Einrichtung:</translation>
    </message>
    <message>
        <source>Item</source>
        <translation>Termin</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Wann</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>Details</translation>
    </message>
    <message>
        <source>Calendar UID</source>
        <translation>Kalender-UID</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>Event</source>
        <translation>Eintrag</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>Problem</source>
        <translation>Problem</translation>
    </message>
    <message>
        <source>Changes</source>
        <translation>Änderungen</translation>
    </message>
    <message>
        <source>Problems</source>
        <translation>Probleme</translation>
    </message>
    <message>
        <source>People</source>
        <translation>Personen</translation>
    </message>
    <message>
        <source>Places</source>
        <translation>Orte</translation>
    </message>
    <message>
        <source>&amp;Import</source>
        <translation>&amp;Importieren</translation>
    </message>
    <message>
        <source>Import schedules</source>
        <translation>Tagesabläufe importieren</translation>
    </message>
    <message>
        <source>Calendars (*.ics *.csv);;All files (*)</source>
        <translation>Kalender (*.ics *.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>No files yet</source>
        <translation>Noch keine Dateien</translation>
    </message>
    <message numerus="yes">
        <source>%n to add</source>
        <translation>
            <numerusform>%n hinzuzufügen</numerusform>
            <numerusform>%n hinzuzufügen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n to change</source>
        <translation>
            <numerusform>%n zu ändern</numerusform>
            <numerusform>%n zu ändern</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n to remove</source>
        <translation>
            <numerusform>%n zu entfernen</numerusform>
            <numerusform>%n zu entfernen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n unchanged</source>
        <translation>
            <numerusform>%n unverändert</numerusform>
            <numerusform>%n unverändert</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n event(s) outside the dates covered</source>
        <translation>
            <numerusform>%n Eintrag außerhalb des Zeitraums</numerusform>
            <numerusform>%n Einträge außerhalb des Zeitraums</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n problem(s) to fix first (Problems, People, Places); nothing is applied until then.</source>
        <translation>
            <numerusform>Bitte zuerst %n Problem beheben (Probleme, Personen, Orte); bis dahin wird nichts übernommen.</numerusform>
            <numerusform>Bitte zuerst %n Probleme beheben (Probleme, Personen, Orte); bis dahin wird nichts übernommen.</numerusform>
        </translation>
    </message>
    <message>
        <source>Nothing to change.</source>
        <translation>Nichts zu ändern.</translation>
    </message>
    <message>
        <source>Import applies it as one step that Undo takes back.</source>
        <translation>„Importieren“ übernimmt alles in einem Schritt, den „Rückgängig“ wieder zurücknimmt.</translation>
    </message>
    <message>
        <source>Problems (%1)</source>
        <translation>Probleme (%1)</translation>
    </message>
    <message>
        <source>People (%1)</source>
        <translation>Personen (%1)</translation>
    </message>
    <message>
        <source>Places (%1)</source>
        <translation>Orte (%1)</translation>
    </message>
    <message numerus="yes">
        <source>Added (%n)</source>
        <translation>
            <numerusform>Hinzugefügt (%n)</numerusform>
            <numerusform>Hinzugefügt (%n)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Changed (%n)</source>
        <translation>
            <numerusform>Geändert (%n)</numerusform>
            <numerusform>Geändert (%n)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Removed (%n)</source>
        <translation>
            <numerusform>Entfernt (%n)</numerusform>
            <numerusform>Entfernt (%n)</numerusform>
        </translation>
    </message>
    <message>
        <source>— leave out —</source>
        <translation>— auslassen —</translation>
    </message>
    <message>
        <source>Everyone</source>
        <translation>Alle</translation>
    </message>
    <message>
        <source>— no region —</source>
        <translation>— kein Bereich —</translation>
    </message>
    <message numerus="yes">
        <source>Import schedules from %n file(s)</source>
        <translation>
            <numerusform>Tagesabläufe aus %n Datei importieren</numerusform>
            <numerusform>Tagesabläufe aus %n Dateien importieren</numerusform>
        </translation>
    </message>
    <message>
        <source>iCalendar (*.ics)</source>
        <translation>iCalendar (*.ics)</translation>
    </message>
    <message>
        <source>Spreadsheet (*.csv)</source>
        <translation>Tabelle (*.csv)</translation>
    </message>
    <message>
        <source>Export schedules</source>
        <translation>Tagesabläufe exportieren</translation>
    </message>
    <message>
        <source>Cannot export the schedules</source>
        <translation>Die Tagesabläufe können nicht exportiert werden</translation>
    </message>
    <message>
        <source>The home&apos;s time zone “%1” is not known.</source>
        <translation>Die Zeitzone der Einrichtung („%1“) ist unbekannt.</translation>
    </message>
    <message>
        <source>%1 cannot be written: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
</context>
<context>
    <name>musb::ui::SearchPanel</name>
    <message>
        <source>Planning…</source>
        <translation>Wird geplant…</translation>
    </message>
    <message>
        <source>Search residents by name</source>
        <translation>Bewohner:innen nach Namen suchen</translation>
    </message>
    <message>
        <source>Check whom to find; drag to set the order in which the robot looks for them</source>
        <translation>Ankreuzen, wen der Roboter finden soll; ziehen, um die Reihenfolge der Suche festzulegen</translation>
    </message>
    <message>
        <source>Suggest order</source>
        <translation>Reihenfolge vorschlagen</translation>
    </message>
    <message>
        <source>Earliest available first, from their schedules (as the paper orders its queries)</source>
        <translation>Zuerst, wer laut Tagesablauf am frühesten verfügbar ist (wie der Artikel seine Suchanfragen ordnet)</translation>
    </message>
    <message>
        <source>Now</source>
        <translation>Jetzt</translation>
    </message>
    <message>
        <source>Today, from the current time</source>
        <translation>Heute, ab der aktuellen Uhrzeit</translation>
    </message>
    <message>
        <source>at</source>
        <translation>um</translation>
    </message>
    <message>
        <source>after</source>
        <translation>nach</translation>
    </message>
    <message>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <source>Pick on floor</source>
        <translation>Auf Grundriss wählen</translation>
    </message>
    <message>
        <source>Click a room on the floor (with the select tool) to start the robot there</source>
        <translation>Auf dem Grundriss (mit dem Auswahlwerkzeug) einen Raum anklicken, um den Roboter dort starten zu lassen</translation>
    </message>
    <message>
        <source>Use the robot&apos;s position</source>
        <translation>Position des Roboters verwenden</translation>
    </message>
    <message>
        <source>Start where the robot reports it is (needs a connected robot)</source>
        <translation>Dort starten, wo sich der Roboter laut eigener Meldung befindet (braucht einen verbundenen Roboter)</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Beginn</translation>
    </message>
    <message>
        <source>Deadline</source>
        <translation>Frist</translation>
    </message>
    <message>
        <source>Robot starts in</source>
        <translation>Roboter startet in</translation>
    </message>
    <message>
        <source>%1  (%2, %3)</source>
        <translation>%1  (%2, %3)</translation>
    </message>
    <message>
        <source>Home&apos;s start (none set)</source>
        <translation>Standard (nicht festgelegt)</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>The order can be suggested once the home is planned without faults.</source>
        <translation>Eine Reihenfolge kann vorgeschlagen werden, sobald die Einrichtung fehlerfrei geplant ist.</translation>
    </message>
    <message>
        <source>Ordered earliest available first: %1</source>
        <translation>Geordnet nach frühester Verfügbarkeit: %1</translation>
    </message>
    <message>
        <source>Use the robot&apos;s position (%1)</source>
        <translation>Position des Roboters verwenden (%1)</translation>
    </message>
    <message numerus="yes">
        <source>Plan by %1: %n room(s) entered, %2 searched until %3; planned in %4 ms (%5 ms after the change).</source>
        <translation>
            <numerusform>Plan von %1: %n Raum betreten, %2 durchsucht bis %3; geplant in %4 ms (%5 ms nach der Änderung).</numerusform>
            <numerusform>Plan von %1: %n Räume betreten, %2 durchsucht bis %3; geplant in %4 ms (%5 ms nach der Änderung).</numerusform>
        </translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>Resident</source>
        <translation>Bewohner:in</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Raum</translation>
    </message>
    <message>
        <source>Seen by</source>
        <translation>Gesehen von</translation>
    </message>
    <message>
        <source>Seen…</source>
        <translation>Gesehen…</translation>
    </message>
    <message>
        <source>Record that staff saw a resident in a room (also on a room&apos;s context menu)</source>
        <translation>Erfassen, dass das Personal eine Bewohnerin oder einen Bewohner in einem Raum gesehen hat (auch im Kontextmenü eines Raums)</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Remove the selected sighting (it can be undone)</source>
        <translation>Die ausgewählte Sichtung entfernen (lässt sich rückgängig machen)</translation>
    </message>
    <message>
        <source>Find</source>
        <translation>Finden</translation>
    </message>
    <message>
        <source>Whom to find: the checked residents, top to bottom</source>
        <translation>Wen finden: die angekreuzten Bewohner:innen, von oben nach unten</translation>
    </message>
    <message>
        <source>Sightings</source>
        <translation>Sichtungen</translation>
    </message>
    <message>
        <source>The day&apos;s detections: who was seen where, when, by the robot or by staff</source>
        <translation>Die Sichtungen des Tages: wer wo wann gesehen wurde, vom Roboter oder vom Personal</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>staff</source>
        <translation>Personal</translation>
    </message>
    <message>
        <source>robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>Sightings (%1)</source>
        <translation>Sichtungen (%1)</translation>
    </message>
    <message>
        <source>Recorded: %1 seen in %2 at %3</source>
        <translation>Erfasst: %1 gesehen in %2 um %3</translation>
    </message>
    <message>
        <source> (for this session only)</source>
        <translation> (nur für diese Sitzung)</translation>
    </message>
    <message>
        <source>%1 (home&apos;s start)</source>
        <translation>%1 (Standard)</translation>
    </message>
    <message>
        <source>From %1 the plan rests: by then it expects to have found whom it can. On the robot, the search replans after every look and every sighting, so whoever is still missing is looked for again.</source>
        <translation>Ab %1 ruht der Plan: Bis dahin erwartet er, alle Bewohner:innen gefunden zu haben, die er finden kann. Auf dem Roboter plant die Suche nach jedem Nachsehen und jeder Sichtung neu, sodass nach allen, die dann noch fehlen, erneut gesucht wird.</translation>
    </message>
</context>
<context>
    <name>musb::ui::SearchReportView</name>
    <message>
        <source>Resident</source>
        <translation>Bewohner:in</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Where</source>
        <translation>Wo</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Wann</translation>
    </message>
    <message>
        <source>searching…</source>
        <translation>wird gesucht…</translation>
    </message>
    <message>
        <source>found</source>
        <translation>gefunden</translation>
    </message>
    <message>
        <source>NOT FOUND</source>
        <translation>NICHT GEFUNDEN</translation>
    </message>
    <message>
        <source>staff to look</source>
        <translation>Personal soll nachsehen</translation>
    </message>
</context>
<context>
    <name>musb::ui::SelectTool</name>
    <message>
        <source>Select and move</source>
        <translation>Auswählen und verschieben</translation>
    </message>
    <message>
        <source>Move 1 room</source>
        <translation>1 Raum verschieben</translation>
    </message>
    <message numerus="yes">
        <source>Move %n rooms</source>
        <translation>
            <numerusform>%n Raum verschieben</numerusform>
            <numerusform>%n Räume verschieben</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>musb::ui::SightingDialog</name>
    <message>
        <source>Seen by staff</source>
        <translation>Vom Personal gesehen</translation>
    </message>
    <message>
        <source>Type a name or id</source>
        <translation>Name oder Kennung eingeben</translation>
    </message>
    <message>
        <source>&amp;Resident:</source>
        <translation>&amp;Bewohner:in:</translation>
    </message>
    <message>
        <source>R&amp;oom:</source>
        <translation>R&amp;aum:</translation>
    </message>
    <message>
        <source>&amp;Time:</source>
        <translation>&amp;Zeit:</translation>
    </message>
    <message>
        <source>This home is not in a database: the sighting applies to the preview for this session only and is not kept.</source>
        <translation>Diese Einrichtung liegt in keiner Datenbank: Die Sichtung gilt nur für die Vorschau dieser Sitzung und wird nicht gespeichert.</translation>
    </message>
    <message>
        <source>Record</source>
        <translation>Erfassen</translation>
    </message>
</context>
<context>
    <name>musb::ui::SimulationOverlayItem</name>
    <message>
        <source> ✓</source>
        <translation> ✓</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
</context>
<context>
    <name>musb::ui::SimulationPanel</name>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Starten</translation>
    </message>
    <message>
        <source>The same seed gives the same run (as musb simulate --seed)</source>
        <translation>Derselbe Startwert ergibt denselben Durchlauf (wie musb simulate --seed)</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Simulated seconds per second of playback</source>
        <translation>Simulierte Sekunden je Sekunde Wiedergabe</translation>
    </message>
    <message>
        <source>Play / pause (Space)</source>
        <translation>Abspielen / Pause (Leertaste)</translation>
    </message>
    <message>
        <source>&amp;Strategy:</source>
        <translation>&amp;Strategie:</translation>
    </message>
    <message>
        <source>S&amp;eed:</source>
        <translation>Start&amp;wert:</translation>
    </message>
    <message>
        <source>
The query has changed since this run: Run again to follow it.</source>
        <translation>
Die Suchanfrage hat sich seit diesem Durchlauf geändert: erneut starten, um ihr zu folgen.</translation>
    </message>
    <message>
        <source>Simulating…</source>
        <translation>Simulation läuft…</translation>
    </message>
    <message>
        <source>Choose residents to find, then run the query in the simulator.</source>
        <translation>Wählen Sie die zu suchenden Bewohner:innen und führen Sie die Suchanfrage dann im Simulator aus.</translation>
    </message>
    <message>
        <source>Simulating %1 with seed %2…</source>
        <translation>Simuliere %1 mit Startwert %2…</translation>
    </message>
    <message>
        <source>The simulation could not run: %1</source>
        <translation>Die Simulation konnte nicht laufen: %1</translation>
    </message>
    <message>
        <source>%1 min</source>
        <translation>%1 min</translation>
    </message>
    <message>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <source>found %1 in %2 (after %3 min)</source>
        <translation>%1 gefunden in %2 (nach %3 min)</translation>
    </message>
    <message>
        <source>met %1 in %2, not available</source>
        <translation>%1 in %2 angetroffen, nicht verfügbar</translation>
    </message>
    <message>
        <source>%1 not found by the deadline</source>
        <translation>%1 bis zur Frist nicht gefunden</translation>
    </message>
    <message numerus="yes">
        <source>%1, seed %2: found %3 of %4 · mean search time %5 · %n region(s) entered</source>
        <translation>
            <numerusform>%1, Startwert %2: %3 von %4 gefunden · mittlere Suchzeit %5 · %n Bereich betreten</numerusform>
            <numerusform>%1, Startwert %2: %3 von %4 gefunden · mittlere Suchzeit %5 · %n Bereiche betreten</numerusform>
        </translation>
    </message>
    <message>
        <source>musb-belief: this project&apos;s planner (a belief over the rooms, corrected by where the robot looked); musb: the planner as the paper has it; musb-memory: the paper&apos;s with a memory of where it looked; wiw: Weighted Informed Walk; random: Random Walk; oracle: sees where everyone truly is — the limit, in simulation only</source>
        <translation>musb-belief: der Planer dieses Projekts (eine Annahme über die Räume, berichtigt durch die Blicke des Roboters); musb: der Planer wie im Artikel; musb-memory: der des Artikels mit einem Gedächtnis, wo er gesucht hat; wiw: gewichteter informierter Rundgang (Weighted Informed Walk); random: zufälliger Rundgang (Random Walk); oracle: sieht, wo alle wirklich sind — die Grenze, nur in der Simulation</translation>
    </message>
</context>
<context>
    <name>musb::ui::SimulationRun</name>
    <message>
        <source>there is no home to simulate yet</source>
        <translation>es gibt noch keine Einrichtung zum Simulieren</translation>
    </message>
</context>
<context>
    <name>musb::ui::Snapper</name>
    <message>
        <source>off</source>
        <translation>aus</translation>
    </message>
    <message>
        <source>grid %1 m</source>
        <translation>Raster %1 m</translation>
    </message>
    <message>
        <source>vertices</source>
        <translation>Eckpunkte</translation>
    </message>
    <message>
        <source>edges</source>
        <translation>Kanten</translation>
    </message>
</context>
<context>
    <name>musb::ui::TimeBar</name>
    <message>
        <source>Play the plan (Space in the time bar)</source>
        <translation>Plan abspielen (Leertaste in der Zeitleiste)</translation>
    </message>
    <message>
        <source>The time shown on the floor: heatmap and robot position</source>
        <translation>Die auf dem Grundriss gezeigte Zeit: Farbkarte und Position des Roboters</translation>
    </message>
    <message>
        <source>×%1</source>
        <translation>×%1</translation>
    </message>
    <message>
        <source>Playback speed: simulated seconds per second</source>
        <translation>Wiedergabegeschwindigkeit: simulierte Sekunden je Sekunde</translation>
    </message>
</context>
<context>
    <name>musb::ui::TimelineWidget</name>
    <message>
        <source>Choose a resident to see their day.</source>
        <translation>Wählen Sie eine Bewohner:in, um ihren Tag zu sehen.</translation>
    </message>
    <message>
        <source>%1 is absent on this date.</source>
        <translation>%1 ist an diesem Datum abwesend.</translation>
    </message>
    <message>
        <source>Refused: %1.</source>
        <translation>Abgelehnt: %1.</translation>
    </message>
    <message>
        <source>%1–%2 in %3</source>
        <translation>%1–%2, Raum: %3</translation>
    </message>
    <message>
        <source>may be disturbed</source>
        <translation>darf gestört werden</translation>
    </message>
    <message>
        <source>not to be disturbed</source>
        <translation>darf nicht gestört werden</translation>
    </message>
</context>
<context>
    <name>musb::ui::VertexTool</name>
    <message>
        <source>Edit vertices</source>
        <translation>Eckpunkte bearbeiten</translation>
    </message>
    <message>
        <source>%1 would keep fewer than three corners: delete the room instead.</source>
        <translation>%1 hätte weniger als drei Ecken: löschen Sie stattdessen den Raum.</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
</context>
</TS>
