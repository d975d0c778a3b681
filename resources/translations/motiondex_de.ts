<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>About</name>
    <message>
        <source>&lt;h3&gt;MotionDex %1&lt;/h3&gt;&lt;p&gt;Capture, label and search motion: data-glove gestures and body motion capture.&lt;/p&gt;&lt;p&gt;Indexing and similarity follow C. Li and B. Prabhakaran, &lt;i&gt;A Novel Indexing Approach for Efficient and Fast Similarity Search of Captured Motions&lt;/i&gt; (interval-tree index over SVD feature vectors), and the Ψ (Psi) similarity measure of Li &amp;amp; Prabhakaran (2005).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Licence:&lt;/b&gt; MotionDex is free software under the MIT licence (&lt;a href=&apos;https://opensource.org/license/mit&apos;&gt;opensource.org/license/mit&lt;/a&gt;; the full text is the file LICENSE of the sources). Copyright 2026 MotionDex developers.&lt;/p&gt;&lt;p&gt;Built with:&lt;/p&gt;&lt;ul&gt;&lt;li&gt;Qt %2 — GNU LGPL version 3 — widgets, Qt Charts, Qt SQL, Qt Concurrent&lt;/li&gt;&lt;li&gt;Eigen %3.%4.%5 — Mozilla Public License 2.0 — linear algebra&lt;/li&gt;&lt;li&gt;hidapi — BSD-style licence (one of its three licence options) — HID data gloves&lt;/li&gt;&lt;li&gt;SQLite — public domain — the take library&lt;/li&gt;&lt;/ul&gt;</source>
        <translation>&lt;h3&gt;MotionDex %1&lt;/h3&gt;&lt;p&gt;Bewegungen aufzeichnen, bezeichnen und durchsuchen: Gesten mit dem Datenhandschuh und Motion Capture des Körpers.&lt;/p&gt;&lt;p&gt;Indizierung und Ähnlichkeit folgen C. Li und B. Prabhakaran, &lt;i&gt;A Novel Indexing Approach for Efficient and Fast Similarity Search of Captured Motions&lt;/i&gt; (Intervallbaum-Index über SVD-Merkmalsvektoren), sowie dem Ähnlichkeitsmaß Ψ (Psi) von Li &amp;amp; Prabhakaran (2005).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Lizenz:&lt;/b&gt; MotionDex ist freie Software unter der MIT-Lizenz (&lt;a href=&apos;https://opensource.org/license/mit&apos;&gt;opensource.org/license/mit&lt;/a&gt;; der vollständige Text steht in der Datei LICENSE der Quellen). Copyright 2026 die MotionDex-Entwickler.&lt;/p&gt;&lt;p&gt;Erstellt mit:&lt;/p&gt;&lt;ul&gt;&lt;li&gt;Qt %2 — GNU LGPL Version 3 — Widgets, Qt Charts, Qt SQL, Qt Concurrent&lt;/li&gt;&lt;li&gt;Eigen %3.%4.%5 — Mozilla Public License 2.0 — lineare Algebra&lt;/li&gt;&lt;li&gt;hidapi — BSD-artige Lizenz (eine seiner drei Lizenzoptionen) — HID-Datenhandschuhe&lt;/li&gt;&lt;li&gt;SQLite — gemeinfrei — die Aufnahmebibliothek&lt;/li&gt;&lt;/ul&gt;</translation>
    </message>
    <message>
        <source>About MotionDex</source>
        <translation>Über MotionDex</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>Close the About box (Esc)</source>
        <translation>Das Fenster „Über MotionDex“ schließen (Esc)</translation>
    </message>
</context>
<context>
    <name>Help</name>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Ψ (Psi)&lt;/b&gt; measures how alike two motions are, from 0 to 1. Each take is summarised by the directions in which its channels move together (the singular vectors of its SVD) and by how much of the motion each direction carries. Ψ compares these directions, weighted by their share of the motion: &lt;b&gt;1&lt;/b&gt; is the same motion, values near 0 are unrelated motions. The bar in the Ψ column shows it.&lt;/p&gt;&lt;p&gt;Ψ alone does not say &quot;match&quot;: a library of similar signs gives every take a high Ψ. The verdict compares the best label with the next best one against thresholds calibrated on the library itself.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Ψ (Psi)&lt;/b&gt; misst, wie ähnlich sich zwei Bewegungen sind, von 0 bis 1. Jede Aufnahme wird durch die Richtungen zusammengefasst, in denen sich ihre Kanäle gemeinsam bewegen (die Singulärvektoren ihrer SVD), und dadurch, wie viel der Bewegung jede Richtung trägt. Ψ vergleicht diese Richtungen, gewichtet nach ihrem Anteil an der Bewegung: &lt;b&gt;1&lt;/b&gt; ist dieselbe Bewegung, Werte nahe 0 sind Bewegungen ohne Zusammenhang. Der Balken in der Spalte Ψ zeigt den Wert an.&lt;/p&gt;&lt;p&gt;Ψ allein bedeutet noch keinen „Treffer“: In einer Bibliothek ähnlicher Gebärden erhält jede Aufnahme ein hohes Ψ. Das Urteil vergleicht die beste Bezeichnung mit der nächstbesten anhand von Schwellen, die auf der Bibliothek selbst kalibriert sind.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;The &lt;b&gt;verdict&lt;/b&gt; answers &quot;which sign was this?&quot; (or, with an expected label, &quot;was this that sign?&quot;): &lt;font color=&apos;#15803d&apos;&gt;&lt;b&gt;match&lt;/b&gt;&lt;/font&gt;, &lt;font color=&apos;#a16207&apos;&gt;&lt;b&gt;uncertain&lt;/b&gt;&lt;/font&gt; or &lt;font color=&apos;#b91c1c&apos;&gt;&lt;b&gt;no match&lt;/b&gt;&lt;/font&gt;.&lt;/p&gt;&lt;p&gt;Its &lt;i&gt;score&lt;/i&gt; is by default how many times closer the best label is than the best other label: (1 − Ψ of the best other label) ÷ (1 − Ψ of the best match). The thresholds are calibrated on the library by leaving each take (with its session) out: &lt;i&gt;match needs&lt;/i&gt; the score that at most the chosen false-accept rate (Tuning tab, 5% by default) of the library&apos;s wrong answers reach; below the uncertain threshold (30% of the wrong answers) it is no match. The percentage shown is the share of wrong answers that scored this high: the lower, the safer.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Das &lt;b&gt;Urteil&lt;/b&gt; beantwortet die Frage „Welche Gebärde war das?“ (oder, mit einer erwarteten Bezeichnung, „War das diese Gebärde?“): &lt;font color=&apos;#15803d&apos;&gt;&lt;b&gt;Treffer&lt;/b&gt;&lt;/font&gt;, &lt;font color=&apos;#a16207&apos;&gt;&lt;b&gt;unsicher&lt;/b&gt;&lt;/font&gt; oder &lt;font color=&apos;#b91c1c&apos;&gt;&lt;b&gt;kein Treffer&lt;/b&gt;&lt;/font&gt;.&lt;/p&gt;&lt;p&gt;Sein &lt;i&gt;Wert&lt;/i&gt; gibt standardmäßig an, um das Wievielfache die beste Bezeichnung näher liegt als die beste andere Bezeichnung: (1 − Ψ der besten anderen Bezeichnung) ÷ (1 − Ψ des besten Treffers). Die Schwellen werden auf der Bibliothek kalibriert, indem jede Aufnahme (mit ihrer Sitzung) ausgelassen wird: &lt;i&gt;Treffer ab&lt;/i&gt; ist der Wert, den höchstens die gewählte Falschakzeptanzrate (Tab „Feinabstimmung“, standardmäßig 5 %) der falschen Antworten der Bibliothek erreicht; unterhalb der Schwelle für „unsicher“ (30 % der falschen Antworten) ist es kein Treffer. Der angezeigte Prozentsatz ist der Anteil der falschen Antworten, die einen so hohen Wert erreichten: je niedriger, desto sicherer.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>ImportReport</name>
    <message numerus="yes">
        <source>%n take(s) imported</source>
        <translation>
            <numerusform>%n Aufnahme importiert</numerusform>
            <numerusform>%n Aufnahmen importiert</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n refused</source>
        <translation>
            <numerusform>, %n abgelehnt</numerusform>
            <numerusform>, %n abgelehnt</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n not stored</source>
        <translation>
            <numerusform>, %n nicht gespeichert</numerusform>
            <numerusform>, %n nicht gespeichert</numerusform>
        </translation>
    </message>
    <message>
        <source> (cancelled)</source>
        <translation> (abgebrochen)</translation>
    </message>
</context>
<context>
    <name>IndexSummary</name>
    <message>
        <source>library empty</source>
        <translation>Bibliothek leer</translation>
    </message>
    <message>
        <source>index up to date</source>
        <translation>Index aktuell</translation>
    </message>
    <message>
        <source>rebuilding the index…</source>
        <translation>Index wird neu aufgebaut…</translation>
    </message>
    <message numerus="yes">
        <source>%n take(s) changed since the last rebuild</source>
        <translation>
            <numerusform>%n Aufnahme seit dem letzten Neuaufbau geändert</numerusform>
            <numerusform>%n Aufnahmen seit dem letzten Neuaufbau geändert</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>LibraryLayout</name>
    <message numerus="yes">
        <source>%n channel(s) (%1)</source>
        <translation>
            <numerusform>%n Kanal (%1)</numerusform>
            <numerusform>%n Kanäle (%1)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;br&gt;No take is indexed yet: import or record takes.</source>
        <translation>&lt;br&gt;Noch keine Aufnahme indiziert: Importieren Sie Aufnahmen oder zeichnen Sie welche auf.</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;b&gt;%1&lt;/b&gt; takes indexed</source>
        <translation>&lt;br&gt;&lt;b&gt;%1&lt;/b&gt; Aufnahmen indiziert</translation>
    </message>
    <message numerus="yes">
        <source>, &lt;font color=&apos;#9a3412&apos;&gt;%n not indexable&lt;/font&gt; (see the Indexed column)</source>
        <translation>
            <numerusform>, &lt;font color=&apos;#9a3412&apos;&gt;%n nicht indizierbar&lt;/font&gt; (siehe Spalte „Indiziert“)</numerusform>
            <numerusform>, &lt;font color=&apos;#9a3412&apos;&gt;%n nicht indizierbar&lt;/font&gt; (siehe Spalte „Indiziert“)</numerusform>
        </translation>
    </message>
    <message>
        <source>&lt;br&gt;Normalisation: %1 · search: %2&lt;br&gt;%3 levels, ε = %4&lt;br&gt;Entries per level: %5&lt;br&gt;Tree: %6 of %7 levels as nodes, %8 leaves; a take is in %9 leaves on average</source>
        <translation>&lt;br&gt;Normalisierung: %1 · Suche: %2&lt;br&gt;%3 Ebenen, ε = %4&lt;br&gt;Einträge je Ebene: %5&lt;br&gt;Baum: %6 von %7 Ebenen als Knoten, %8 Blätter; eine Aufnahme liegt im Mittel in %9 Blättern</translation>
    </message>
    <message>
        <source>&lt;br&gt;Last rebuild: %1 ms for %2 takes (insert %3 µs per take, calibration %4 ms)</source>
        <translation>&lt;br&gt;Letzter Neuaufbau: %1 ms für %2 Aufnahmen (Einfügen %3 µs je Aufnahme, Kalibrierung %4 ms)</translation>
    </message>
    <message>
        <source> at %1</source>
        <translation> um %1</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;font color=&apos;#b00&apos;&gt;Last rebuild failed: %1&lt;/font&gt;</source>
        <translation>&lt;br&gt;&lt;font color=&apos;#b00&apos;&gt;Letzter Neuaufbau fehlgeschlagen: %1&lt;/font&gt;</translation>
    </message>
    <message>
        <source>Motion takes (%1);;All files (*)</source>
        <translation>Bewegungsaufnahmen (%1);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>%1 µs</source>
        <translation>%1 µs</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>&lt;font color=&apos;#15803d&apos;&gt;&lt;b&gt;Match: %1&lt;/b&gt;&lt;/font&gt;</source>
        <translation>&lt;font color=&apos;#15803d&apos;&gt;&lt;b&gt;Treffer: %1&lt;/b&gt;&lt;/font&gt;</translation>
    </message>
    <message>
        <source>&lt;font color=&apos;#15803d&apos;&gt;&lt;b&gt;Yes, this was %1&lt;/b&gt;&lt;/font&gt;</source>
        <translation>&lt;font color=&apos;#15803d&apos;&gt;&lt;b&gt;Ja, das war %1&lt;/b&gt;&lt;/font&gt;</translation>
    </message>
    <message>
        <source>&lt;font color=&apos;#a16207&apos;&gt;&lt;b&gt;Uncertain&lt;/b&gt;&lt;/font&gt;: it looks most like %1</source>
        <translation>&lt;font color=&apos;#a16207&apos;&gt;&lt;b&gt;Unsicher&lt;/b&gt;&lt;/font&gt;: am ähnlichsten ist %1</translation>
    </message>
    <message>
        <source>&lt;font color=&apos;#b91c1c&apos;&gt;&lt;b&gt;No match&lt;/b&gt;&lt;/font&gt;</source>
        <translation>&lt;font color=&apos;#b91c1c&apos;&gt;&lt;b&gt;Kein Treffer&lt;/b&gt;&lt;/font&gt;</translation>
    </message>
    <message>
        <source>&lt;font color=&apos;#b91c1c&apos;&gt;&lt;b&gt;Not %1&lt;/b&gt;&lt;/font&gt;</source>
        <translation>&lt;font color=&apos;#b91c1c&apos;&gt;&lt;b&gt;Nicht %1&lt;/b&gt;&lt;/font&gt;</translation>
    </message>
    <message>
        <source>&lt;br&gt;score %1 (match needs %2; %3% of the library&apos;s wrong answers score this high)</source>
        <translation>&lt;br&gt;Wert %1 (Treffer ab %2; %3 % der falschen Antworten der Bibliothek erreichen diesen Wert)</translation>
    </message>
    <message>
        <source>No take of this layout: the motion has %1 channels, the library&apos;s takes have %2.</source>
        <translation>Keine Aufnahme mit diesem Aufbau: Die Bewegung hat %1 Kanäle, die Aufnahmen der Bibliothek haben %2.</translation>
    </message>
    <message>
        <source>No ranking for this motion: %1.</source>
        <translation>Keine Rangfolge für diese Bewegung: %1.</translation>
    </message>
    <message>
        <source>pruning rate</source>
        <translation>Verwerfungsrate</translation>
    </message>
    <message>
        <source>recall</source>
        <translation>Recall</translation>
    </message>
    <message>
        <source>applied (%1)</source>
        <translation>angewendet (%1)</translation>
    </message>
    <message>
        <source>takes</source>
        <translation>Aufnahmen</translation>
    </message>
    <message>
        <source>a lesson needs a name</source>
        <translation>eine Lektion braucht einen Namen</translation>
    </message>
    <message>
        <source>the lesson name &quot;%1&quot; begins or ends with a space</source>
        <translation>der Lektionsname „%1“ beginnt oder endet mit einem Leerzeichen</translation>
    </message>
    <message>
        <source>the lesson name is %1 characters long, at most %2 are allowed</source>
        <translation>der Lektionsname ist %1 Zeichen lang, erlaubt sind höchstens %2</translation>
    </message>
    <message>
        <source>the lesson name holds a control character (a tab, a line break)</source>
        <translation>der Lektionsname enthält ein Steuerzeichen (Tabulator, Zeilenumbruch)</translation>
    </message>
    <message>
        <source>&lt;br&gt;Memory: %1 (tree %2, exact search %3, Ψ %4, frames for DTW %5)</source>
        <translation>&lt;br&gt;Speicher: %1 (Baum %2, exakte Suche %3, Ψ %4, Bilder für DTW %5)</translation>
    </message>
    <message>
        <source>This motion cannot be matched: %1.</source>
        <translation>Diese Bewegung kann nicht zugeordnet werden: %1.</translation>
    </message>
</context>
<context>
    <name>Undo</name>
    <message>
        <source>Relabel &quot;%1&quot; as &quot;%2&quot;</source>
        <translation>„%1“ als „%2“ bezeichnen</translation>
    </message>
    <message numerus="yes">
        <source>Relabel %n take(s) as &quot;%1&quot;</source>
        <translation>
            <numerusform>%n Aufnahme als „%1“ bezeichnen</numerusform>
            <numerusform>%n Aufnahmen als „%1“ bezeichnen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Delete %n take(s)</source>
        <translation>
            <numerusform>%n Aufnahme löschen</numerusform>
            <numerusform>%n Aufnahmen löschen</numerusform>
        </translation>
    </message>
    <message>
        <source>Change the index parameters</source>
        <translation>Die Indexparameter ändern</translation>
    </message>
</context>
<context>
    <name>motiondex::BackgroundWriter</name>
    <message>
        <source>%1 could not be written: %2</source>
        <translation>%1 konnte nicht geschrieben werden: %2</translation>
    </message>
</context>
<context>
    <name>motiondex::CaptureController</name>
    <message>
        <source>HID devices cannot be listed: %1</source>
        <translation>HID-Geräte können nicht aufgelistet werden: %1</translation>
    </message>
    <message>
        <source>Demo replay: %1</source>
        <translation>Demo-Wiedergabe: %1</translation>
    </message>
    <message>
        <source>Replay a take file…</source>
        <translation>Aufnahmedatei wiedergeben…</translation>
    </message>
    <message>
        <source>HID: %1</source>
        <translation>HID: %1</translation>
    </message>
    <message>
        <source>HID glove: none connected (plug one in; it appears here)</source>
        <translation>HID-Handschuh: keiner angeschlossen (schließen Sie einen an; er erscheint dann hier)</translation>
    </message>
    <message>
        <source>Preparing the demo replay…</source>
        <translation>Demo-Wiedergabe wird vorbereitet…</translation>
    </message>
    <message>
        <source>%1 is not a device address.</source>
        <translation>%1 ist keine Geräteadresse.</translation>
    </message>
    <message>
        <source>No HID glove is connected. Plug one in, or choose a demo replay.</source>
        <translation>Kein HID-Handschuh angeschlossen. Schließen Sie einen an oder wählen Sie eine Demo-Wiedergabe.</translation>
    </message>
    <message>
        <source>replay of %1</source>
        <translation>Wiedergabe von %1</translation>
    </message>
    <message>
        <source>replay of &quot;%1&quot;</source>
        <translation>Wiedergabe von „%1“</translation>
    </message>
    <message>
        <source>Source stopped.</source>
        <translation>Quelle gestoppt.</translation>
    </message>
    <message>
        <source>%1 — %2 channels at %3 Hz</source>
        <translation>%1 — %2 Kanäle mit %3 Hz</translation>
    </message>
    <message>
        <source>%1 ended.</source>
        <translation>%1 beendet.</translation>
    </message>
    <message>
        <source>%1 disconnected; the recording so far is kept.</source>
        <translation>%1 wurde getrennt; die bisherige Aufzeichnung bleibt erhalten.</translation>
    </message>
    <message>
        <source>Start a source before recording.</source>
        <translation>Starten Sie vor dem Aufzeichnen eine Quelle.</translation>
    </message>
    <message>
        <source>Nothing was recorded.</source>
        <translation>Es wurde nichts aufgezeichnet.</translation>
    </message>
    <message>
        <source>attempt %1 cut by motion</source>
        <translation>Versuch %1 (nach Bewegung geschnitten)</translation>
    </message>
</context>
<context>
    <name>motiondex::ComparisonPanel</name>
    <message>
        <source>References</source>
        <translation>Referenzen</translation>
    </message>
    <message>
        <source>The label of the reference takes the recording is compared with (a patient&apos;s reference walks)</source>
        <translation>Die Bezeichnung der Referenzaufnahmen, mit denen die Aufzeichnung verglichen wird (die Referenzgänge eines Patienten)</translation>
    </message>
    <message>
        <source>whole recording</source>
        <translation>ganze Aufzeichnung</translation>
    </message>
    <message>
        <source> frames</source>
        <translation> Frames</translation>
    </message>
    <message>
        <source>Window</source>
        <translation>Fenster</translation>
    </message>
    <message>
        <source>The recording is judged in windows of this many frames (0: as a whole), as the CLI&apos;s --window</source>
        <translation>Die Aufzeichnung wird in Fenstern mit so vielen Frames beurteilt (0: als Ganzes), wie mit --window der CLI</translation>
    </message>
    <message>
        <source>Hop</source>
        <translation>Schrittweite</translation>
    </message>
    <message>
        <source>Frames between the starts of two windows</source>
        <translation>Frames zwischen den Anfängen zweier Fenster</translation>
    </message>
    <message>
        <source>By gait c&amp;ycle</source>
        <translation>Nach Gangz&amp;yklus</translation>
    </message>
    <message>
        <source>By gait cycle</source>
        <translation>Nach Gangzyklus</translation>
    </message>
    <message>
        <source>The recording is cut into its strides, where it repeats like a walk, and judged stride by stride instead of in windows, as the CLI&apos;s --cycles</source>
        <translation>Die Aufzeichnung wird dort, wo sie sich wie ein Gang wiederholt, in ihre Doppelschritte zerlegt und Doppelschritt für Doppelschritt statt in Fenstern beurteilt, wie mit --cycles der CLI</translation>
    </message>
    <message>
        <source>Refere&amp;nces:</source>
        <translation>Referen&amp;zen:</translation>
    </message>
    <message>
        <source>&amp;Window:</source>
        <translation>Fenst&amp;er:</translation>
    </message>
    <message>
        <source>Hop:</source>
        <translation>Schrittweite:</translation>
    </message>
    <message>
        <source>Compare each recording made on this tab</source>
        <translation>Aufzeichnungen dieses Tabs vergleichen</translation>
    </message>
    <message>
        <source>Compare recordings</source>
        <translation>Aufzeichnungen vergleichen</translation>
    </message>
    <message>
        <source>A recording made while this tab is shown (Capture ▸ Record) is compared with the references</source>
        <translation>Eine Aufzeichnung, die entsteht, während dieser Tab angezeigt wird (Aufnahme ▸ Aufzeichnen), wird mit den Referenzen verglichen</translation>
    </message>
    <message>
        <source>Compare a recordin&amp;g file…</source>
        <translation>Aufnahmedatei ver&amp;gleichen…</translation>
    </message>
    <message>
        <source>Compare a recording file</source>
        <translation>Aufnahmedatei vergleichen</translation>
    </message>
    <message>
        <source>Compares a take file (a walk recorded elsewhere) with the references</source>
        <translation>Vergleicht eine Aufnahmedatei (einen anderswo aufgezeichneten Gang) mit den Referenzen</translation>
    </message>
    <message>
        <source>No comparison yet.</source>
        <translation>Noch kein Vergleich.</translation>
    </message>
    <message>
        <source>Comparison summary</source>
        <translation>Zusammenfassung des Vergleichs</translation>
    </message>
    <message>
        <source>The recording, its references, and how many windows moved like them</source>
        <translation>Die Aufzeichnung, ihre Referenzen und wie viele Fenster sich wie diese bewegten</translation>
    </message>
    <message>
        <source>How the windows are judged</source>
        <translation>Wie die Fenster beurteilt werden</translation>
    </message>
    <message>
        <source>The windows&apos; thresholds are calibrated on windows of the same length cut from the library&apos;s other takes; the share of the references&apos; own windows that reach them says what a new recording of the same person may expect</source>
        <translation>Die Schwellen der Fenster werden auf gleich langen Fenstern aus den übrigen Aufnahmen der Bibliothek kalibriert; der Anteil der eigenen Fenster der Referenzen, der sie erreicht, zeigt, was eine neue Aufzeichnung derselben Person erwarten kann</translation>
    </message>
    <message>
        <source>Score of each window against the references</source>
        <translation>Wert jedes Fensters gegenüber den Referenzen</translation>
    </message>
    <message>
        <source>Score over time</source>
        <translation>Wert im Zeitverlauf</translation>
    </message>
    <message>
        <source>Each window&apos;s score against the references, and the threshold a match needs (dashed)</source>
        <translation>Der Wert jedes Fensters gegenüber den Referenzen und die Schwelle, die ein Treffer braucht (gestrichelt)</translation>
    </message>
    <message>
        <source>Channel</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <source>Deviations</source>
        <translation>Abweichungen</translation>
    </message>
    <message>
        <source>Difference</source>
        <translation>Differenz</translation>
    </message>
    <message>
        <source>Usual spread</source>
        <translation>Übliche Streuung</translation>
    </message>
    <message>
        <source>Difference profile</source>
        <translation>Differenzprofil</translation>
    </message>
    <message>
        <source>Each channel, most different first: how far its level and range (mean and standard deviation) lie from the references&apos;, in its own units and in the references&apos; usual spread</source>
        <translation>Jeder Kanal, der abweichendste zuerst: wie weit sein Niveau und seine Spannweite (Mittelwert und Standardabweichung) von denen der Referenzen entfernt liegen, in seinen eigenen Einheiten und in der üblichen Streuung der Referenzen</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Wann</translation>
    </message>
    <message>
        <source>Matched</source>
        <translation>Treffer</translation>
    </message>
    <message>
        <source>Median deviations</source>
        <translation>Median der Abweichungen</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Aufzeichnung</translation>
    </message>
    <message>
        <source>Trend</source>
        <translation>Trend</translation>
    </message>
    <message>
        <source>The earlier comparisons with these references, kept in the library, oldest first, and this one last: how many windows moved like the references, and the profile&apos;s median deviations</source>
        <translation>Die früheren Vergleiche mit diesen Referenzen, in der Bibliothek aufbewahrt, die ältesten zuerst und dieser zuletzt: wie viele Fenster sich wie die Referenzen bewegten und die Median-Abweichungen des Profils</translation>
    </message>
    <message>
        <source>E&amp;xport CSV…</source>
        <translation>CSV e&amp;xportieren…</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>CSV exportieren</translation>
    </message>
    <message>
        <source>The profile, one row per channel, as motiondex-cli compare writes it</source>
        <translation>Das Profil, eine Zeile je Kanal, wie motiondex-cli compare es schreibt</translation>
    </message>
    <message>
        <source>Save rep&amp;ort (PDF)…</source>
        <translation>Bericht s&amp;peichern (PDF)…</translation>
    </message>
    <message>
        <source>Save report</source>
        <translation>Bericht speichern</translation>
    </message>
    <message>
        <source>The printable report: verdicts, the score over time and the difference profile</source>
        <translation>Der druckbare Bericht: Urteile, der Wert im Zeitverlauf und das Differenzprofil</translation>
    </message>
    <message>
        <source>Verdict over time</source>
        <translation>Urteil im Zeitverlauf</translation>
    </message>
    <message>
        <source>Trend over this patient&apos;s comparisons:</source>
        <translation>Verlauf der Vergleiche dieses Patienten:</translation>
    </message>
    <message>
        <source>Compare a recording</source>
        <translation>Aufzeichnung vergleichen</translation>
    </message>
    <message>
        <source>Export the profile</source>
        <translation>Profil exportieren</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Save the comparison report</source>
        <translation>Vergleichsbericht speichern</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Written.</source>
        <translation>Geschrieben.</translation>
    </message>
    <message>
        <source>Comparing %1…</source>
        <translation>%1 wird verglichen…</translation>
    </message>
    <message>
        <source>Not compared: %1</source>
        <translation>Nicht verglichen: %1</translation>
    </message>
    <message numerus="yes">
        <source>%1 against %n reference take(s) labelled &quot;%2&quot;: %3 (score %4, threshold %5)</source>
        <translation>
            <numerusform>%1 gegen %n Referenzaufnahme mit der Bezeichnung „%2“: %3 (Wert %4, Schwelle %5)</numerusform>
            <numerusform>%1 gegen %n Referenzaufnahmen mit der Bezeichnung „%2“: %3 (Wert %4, Schwelle %5)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 against %n reference take(s) labelled &quot;%2&quot;: %3 stride(s), %4 match, %5 uncertain, %6 no match</source>
        <translation>
            <numerusform>%1 gegen %n Referenzaufnahme mit der Bezeichnung „%2“: %3 Doppelschritt(e), %4 Treffer, %5 unsicher, %6 kein Treffer</numerusform>
            <numerusform>%1 gegen %n Referenzaufnahmen mit der Bezeichnung „%2“: %3 Doppelschritt(e), %4 Treffer, %5 unsicher, %6 kein Treffer</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 against %n reference take(s) labelled &quot;%2&quot;: %3 window(s), %4 match, %5 uncertain, %6 no match</source>
        <translation>
            <numerusform>%1 gegen %n Referenzaufnahme mit der Bezeichnung „%2“: %3 Fenster, %4 Treffer, %5 unsicher, %6 kein Treffer</numerusform>
            <numerusform>%1 gegen %n Referenzaufnahmen mit der Bezeichnung „%2“: %3 Fenster, %4 Treffer, %5 unsicher, %6 kein Treffer</numerusform>
        </translation>
    </message>
    <message>
        <source>score</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>match threshold</source>
        <translation>Trefferschwelle</translation>
    </message>
    <message>
        <source>Score of each stride against the references</source>
        <translation>Wert jedes Doppelschritts gegenüber den Referenzen</translation>
    </message>
    <message>
        <source>first frame of the stride</source>
        <translation>erster Frame des Doppelschritts</translation>
    </message>
    <message>
        <source>first frame of the window</source>
        <translation>erster Frame des Fensters</translation>
    </message>
    <message>
        <source>now</source>
        <translation>jetzt</translation>
    </message>
    <message>
        <source>%1 of %2 strides (%3%)</source>
        <translation>%1 von %2 Doppelschritten (%3 %)</translation>
    </message>
    <message>
        <source>%1 of %2 windows (%3%)</source>
        <translation>%1 von %2 Fenstern (%3 %)</translation>
    </message>
    <message>
        <source>%1: there is no comparison to write yet</source>
        <translation>%1: Es gibt noch keinen Vergleich zum Schreiben</translation>
    </message>
    <message>
        <source>%1: another export is still being written</source>
        <translation>%1: Ein anderer Export wird noch geschrieben</translation>
    </message>
    <message>
        <source>Comparison with the references</source>
        <translation>Vergleich mit den Referenzen</translation>
    </message>
    <message>
        <source>whole recording: match</source>
        <translation>ganze Aufzeichnung: Treffer</translation>
    </message>
    <message>
        <source>whole recording: not a match</source>
        <translation>ganze Aufzeichnung: kein Treffer</translation>
    </message>
    <message>
        <source>Score of the whole recording against the references</source>
        <translation>Wert der ganzen Aufnahme gegenüber den Referenzen</translation>
    </message>
    <message>
        <source>frame</source>
        <translation>Frame</translation>
    </message>
</context>
<context>
    <name>motiondex::HelpBrowser</name>
    <message>
        <source>MotionDex user guide</source>
        <translation>MotionDex-Benutzerhandbuch</translation>
    </message>
    <message>
        <source>User guide</source>
        <translation>Benutzerhandbuch</translation>
    </message>
    <message>
        <source>The MotionDex user guide: links jump to sections; Alt+Left goes back</source>
        <translation>Das MotionDex-Benutzerhandbuch: Links springen zu Abschnitten; Alt+Links geht zurück</translation>
    </message>
    <message>
        <source>Close the user guide</source>
        <translation>Benutzerhandbuch schließen</translation>
    </message>
    <message>
        <source>Close the user guide (Esc); F1 opens it again</source>
        <translation>Benutzerhandbuch schließen (Esc); F1 öffnet es wieder</translation>
    </message>
    <message>
        <source>&amp;Back</source>
        <translation>&amp;Zurück</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Zurück</translation>
    </message>
    <message>
        <source>Back to the previous place in the guide (Alt+Left)</source>
        <translation>Zurück zur vorherigen Stelle im Handbuch (Alt+Links)</translation>
    </message>
    <message>
        <source>&amp;Contents</source>
        <translation>&amp;Inhalt</translation>
    </message>
    <message>
        <source>Contents</source>
        <translation>Inhalt</translation>
    </message>
    <message>
        <source>Back to the top of the guide and its contents</source>
        <translation>Zurück zum Anfang des Handbuchs und zu seinem Inhaltsverzeichnis</translation>
    </message>
</context>
<context>
    <name>motiondex::ImportOptionsDialog</name>
    <message>
        <source>Import options</source>
        <translation>Importoptionen</translation>
    </message>
    <message>
        <source>File name without its take number</source>
        <translation>Dateiname ohne Aufnahmenummer</translation>
    </message>
    <message>
        <source>Parent folder</source>
        <translation>Übergeordneter Ordner</translation>
    </message>
    <message>
        <source>Label from</source>
        <translation>Bezeichnung aus</translation>
    </message>
    <message>
        <source>Where an imported take&apos;s label comes from: its file name without the take number (wave-3.csv is &quot;wave&quot;) or the folder it is in (wave/3.csv is &quot;wave&quot;)</source>
        <translation>Woher die Bezeichnung einer importierten Aufnahme kommt: aus ihrem Dateinamen ohne Aufnahmenummer (wave-3.csv wird zu „wave“) oder aus dem Ordner, in dem sie liegt (wave/3.csv wird zu „wave“)</translation>
    </message>
    <message>
        <source>Joint positions</source>
        <translation>Gelenkpositionen</translation>
    </message>
    <message>
        <source>Joint angles</source>
        <translation>Gelenkwinkel</translation>
    </message>
    <message>
        <source>Skeletal takes</source>
        <translation>Skelettaufnahmen</translation>
    </message>
    <message>
        <source>What a skeleton file (BVH, ASF/AMC) becomes: the joints&apos; positions, or their angles</source>
        <translation>Was aus einer Skelettdatei (BVH, ASF/AMC) wird: die Positionen der Gelenke oder ihre Winkel</translation>
    </message>
    <message>
        <source>Positions relative to the root (C3D: to the markers&apos; centre)</source>
        <translation>Positionen relativ zur Wurzel (C3D: zum Mittelpunkt der Marker)</translation>
    </message>
    <message>
        <source>Positions relative to the root</source>
        <translation>Positionen relativ zur Wurzel</translation>
    </message>
    <message>
        <source>Joint positions relative to the body&apos;s root (C3D: to the markers&apos; centre), so that where in the room the motion happened does not count</source>
        <translation>Gelenkpositionen relativ zur Wurzel des Körpers (C3D: zum Mittelpunkt der Marker), damit nicht zählt, wo im Raum die Bewegung stattfand</translation>
    </message>
    <message>
        <source>Turn the first frame&apos;s heading to zero</source>
        <translation>Blickrichtung des ersten Frames auf null drehen</translation>
    </message>
    <message>
        <source>Turn each take so that the body faces the same way in its first frame, so that the walking direction does not count</source>
        <translation>Jede Aufnahme so drehen, dass der Körper im ersten Frame in dieselbe Richtung blickt, damit die Gehrichtung nicht zählt</translation>
    </message>
    <message>
        <source>Divide positions by the body&apos;s height</source>
        <translation>Positionen durch die Körpergröße teilen</translation>
    </message>
    <message>
        <source>Divide positions by the body&apos;s height, so that a tall and a short performer compare</source>
        <translation>Positionen durch die Körpergröße teilen, damit große und kleine Personen vergleichbar sind</translation>
    </message>
    <message>
        <source>Interpolate missing markers (C3D)</source>
        <translation>Fehlende Marker interpolieren (C3D)</translation>
    </message>
    <message>
        <source>Interpolate missing markers</source>
        <translation>Fehlende Marker interpolieren</translation>
    </message>
    <message>
        <source>Fill the frames where a C3D marker was not seen by interpolating between its neighbours</source>
        <translation>Frames, in denen ein C3D-Marker nicht erfasst wurde, durch Interpolation zwischen seinen Nachbarn füllen</translation>
    </message>
    <message>
        <source>3D points (markers)</source>
        <translation>3D-Punkte (Marker)</translation>
    </message>
    <message>
        <source>Analog channels</source>
        <translation>Analogkanäle</translation>
    </message>
    <message>
        <source>C3D content: points or analog channels</source>
        <translation>C3D-Inhalt: Punkte oder Analogkanäle</translation>
    </message>
    <message>
        <source>What a C3D file gives: its markers&apos; positions, or its analog channels (force plates, EMG) at their own sample rate. A file with only analog channels needs &quot;Analog channels&quot;.</source>
        <translation>Was eine C3D-Datei liefert: die Positionen ihrer Marker oder ihre Analogkanäle (Kraftmessplatten, EMG) mit deren eigener Abtastrate. Eine Datei nur mit Analogkanälen braucht „Analogkanäle“.</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>keep the file&apos;s rate</source>
        <translation>Rate der Datei beibehalten</translation>
    </message>
    <message>
        <source>Resample to</source>
        <translation>Neu abtasten auf</translation>
    </message>
    <message>
        <source>Resample every imported take to this frame rate; 0 keeps each file&apos;s own rate</source>
        <translation>Jede importierte Aufnahme auf diese Framerate neu abtasten; 0 behält die eigene Rate jeder Datei bei</translation>
    </message>
    <message>
        <source>Rate of delimited text</source>
        <translation>Rate von Text mit Trennzeichen</translation>
    </message>
    <message>
        <source>The frame rate of CSV and other delimited text files that have no time column</source>
        <translation>Die Framerate von CSV- und anderen Textdateien mit Trennzeichen, die keine Zeitspalte haben</translation>
    </message>
    <message>
        <source>all but a label column, or e.g. 0,1,5</source>
        <translation>alle außer einer Bezeichnungsspalte, oder z. B. 0,1,5</translation>
    </message>
    <message>
        <source>Columns of delimited text</source>
        <translation>Spalten von Text mit Trennzeichen</translation>
    </message>
    <message>
        <source>Which columns of a delimited text file are channels, counted from 0 (e.g. 0,1,5); empty takes every numeric column but a label column</source>
        <translation>Welche Spalten einer Textdatei mit Trennzeichen Kanäle sind, gezählt ab 0 (z. B. 0,1,5); leer nimmt jede numerische Spalte außer einer Bezeichnungsspalte</translation>
    </message>
    <message>
        <source>Skeletal takes (BVH, ASF/AMC)</source>
        <translation>Skelettaufnahmen (BVH, ASF/AMC)</translation>
    </message>
    <message>
        <source>C3D</source>
        <translation>C3D</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <source>Use these options for the next imports</source>
        <translation>Diese Optionen für die nächsten Importe verwenden</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Keep the previous options</source>
        <translation>Die bisherigen Optionen behalten</translation>
    </message>
</context>
<context>
    <name>motiondex::LibraryPanel</name>
    <message>
        <source>Search the library</source>
        <translation>Bibliothek durchsuchen</translation>
    </message>
    <message>
        <source>Takes of the library</source>
        <translation>Aufnahmen der Bibliothek</translation>
    </message>
    <message>
        <source>The takes of the library: double-click a label to rename it, Enter or a double-click elsewhere matches the take; select several with Ctrl or Shift</source>
        <translation>Die Aufnahmen der Bibliothek: Ein Doppelklick auf eine Bezeichnung benennt sie um, die Eingabetaste oder ein Doppelklick an anderer Stelle gleicht die Aufnahme ab; mehrere mit Strg oder Umschalt auswählen</translation>
    </message>
    <message>
        <source>&lt;p&gt;Every take of the open library, one per row: its label (what it shows, e.g. a sign), performer, source file, when it was added, its frames and whether it is in the index.&lt;/p&gt;&lt;p&gt;Double-click a &lt;b&gt;label&lt;/b&gt; to change it. Enter or a double-click on another column &lt;b&gt;matches&lt;/b&gt; the take against the rest of the library (Ctrl+M). Select several rows with Ctrl or Shift to relabel (F2), export (Ctrl+E) or delete (Del) them together; Edit ▸ Undo takes it back. Click a column header to sort.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Jede Aufnahme der geöffneten Bibliothek, eine pro Zeile: ihre Bezeichnung (was sie zeigt, z. B. eine Gebärde), Person, Quelldatei, wann sie hinzugefügt wurde, ihre Frames und ob sie im Index ist.&lt;/p&gt;&lt;p&gt;Doppelklicken Sie auf eine &lt;b&gt;Bezeichnung&lt;/b&gt;, um sie zu ändern. Die Eingabetaste oder ein Doppelklick auf eine andere Spalte startet einen &lt;b&gt;Abgleich&lt;/b&gt; der Aufnahme mit dem Rest der Bibliothek (Strg+M). Wählen Sie mit Strg oder Umschalt mehrere Zeilen aus, um sie gemeinsam neu zu bezeichnen (F2), zu exportieren (Strg+E) oder zu löschen (Entf); Bearbeiten ▸ Rückgängig nimmt das zurück. Klicken Sie auf einen Spaltenkopf, um zu sortieren.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>The state of the library&apos;s index and what it holds</source>
        <translation>Der Zustand des Bibliotheksindex und was er enthält</translation>
    </message>
    <message>
        <source>&lt;p&gt;The library&apos;s &lt;b&gt;index&lt;/b&gt;: an interval tree over the takes&apos; SVD feature vectors, rebuilt in the background after every change. ε and the levels are set in the Tuning tab.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Der &lt;b&gt;Index&lt;/b&gt; der Bibliothek: ein Intervallbaum über den SVD-Merkmalsvektoren der Aufnahmen, nach jeder Änderung im Hintergrund neu aufgebaut. ε und die Ebenen werden im Tab „Feinabstimmung“ eingestellt.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Index</source>
        <translation>Index</translation>
    </message>
    <message>
        <source>No library is open.</source>
        <translation>Keine Bibliothek geöffnet.</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>%1 wird geöffnet…</translation>
    </message>
    <message>
        <source>No library open: %1</source>
        <translation>Keine Bibliothek geöffnet: %1</translation>
    </message>
    <message numerus="yes">
        <source>Library: &lt;b&gt;%1&lt;/b&gt; — %n take(s)%2</source>
        <translation>
            <numerusform>Bibliothek: &lt;b&gt;%1&lt;/b&gt; — %n Aufnahme%2</numerusform>
            <numerusform>Bibliothek: &lt;b&gt;%1&lt;/b&gt; — %n Aufnahmen%2</numerusform>
        </translation>
    </message>
    <message>
        <source> (read-only: it can be searched, not changed)</source>
        <translation> (schreibgeschützt: durchsuchbar, aber nicht änderbar)</translation>
    </message>
    <message>
        <source>Search label, performer, source, lesson…</source>
        <translation>Bezeichnung, Person, Quelle, Lektion suchen…</translation>
    </message>
    <message>
        <source>Show only the takes whose label, performer, source or lessons contain this text (Ctrl+F)</source>
        <translation>Nur die Aufnahmen zeigen, deren Bezeichnung, Person, Quelle oder Lektionen diesen Text enthalten (Strg+F)</translation>
    </message>
</context>
<context>
    <name>motiondex::LibrarySession</name>
    <message>
        <source>The library is still opening.</source>
        <translation>Die Bibliothek wird noch geöffnet.</translation>
    </message>
    <message>
        <source>No library is open.</source>
        <translation>Keine Bibliothek geöffnet.</translation>
    </message>
    <message>
        <source>The library is empty: enroll or import takes to match against.</source>
        <translation>Die Bibliothek ist leer: Lernen Sie Aufnahmen ein oder importieren Sie welche, um damit abzugleichen.</translation>
    </message>
    <message>
        <source>The index is being built; matches appear when it is ready.</source>
        <translation>Der Index wird aufgebaut; Treffer erscheinen, sobald er fertig ist.</translation>
    </message>
    <message>
        <source>None of the library&apos;s takes can be indexed (see the Indexed column).</source>
        <translation>Keine der Aufnahmen der Bibliothek kann indiziert werden (siehe Spalte „Indiziert“).</translation>
    </message>
    <message>
        <source>The index is empty.</source>
        <translation>Der Index ist leer.</translation>
    </message>
    <message numerus="yes">
        <source>%n match(es)</source>
        <translation>
            <numerusform>%n Treffer</numerusform>
            <numerusform>%n Treffer</numerusform>
        </translation>
    </message>
    <message>
        <source>the trace</source>
        <translation>Suchpfad</translation>
    </message>
</context>
<context>
    <name>motiondex::LibraryStore</name>
    <message>
        <source>The server refused the change to %1: your role may not make it (%2). Nothing was changed.</source>
        <translation>Der Server hat die Änderung an %1 abgelehnt: Ihre Rolle darf sie nicht vornehmen (%2). Es wurde nichts geändert.</translation>
    </message>
    <message>
        <source>The database of %1 does not exist on the server. Ask its administrator to create it (createdb), then open it again.</source>
        <translation>Die Datenbank von %1 existiert auf dem Server nicht. Bitten Sie die Administration, sie anzulegen (createdb), und öffnen Sie sie dann erneut.</translation>
    </message>
    <message>
        <source>The server of %1 refused the login: give the password to PostgreSQL in ~/.pgpass or PGPASSWORD (MotionDex does not keep passwords). The server said: %2</source>
        <translation>Der Server von %1 hat die Anmeldung abgelehnt: Geben Sie PostgreSQL das Passwort in ~/.pgpass oder PGPASSWORD (MotionDex speichert keine Passwörter). Der Server meldete: %2</translation>
    </message>
    <message>
        <source>The server of %1 cannot be reached: %2</source>
        <translation>Der Server von %1 ist nicht erreichbar: %2</translation>
    </message>
    <message>
        <source>The server of %1 accepts only reads; nothing was changed.</source>
        <translation>Der Server von %1 erlaubt nur Lesezugriffe; es wurde nichts geändert.</translation>
    </message>
    <message>
        <source>The library %1 is locked by another program. Close it there or choose another library.</source>
        <translation>Die Bibliothek %1 ist von einem anderen Programm gesperrt. Schließen Sie sie dort oder wählen Sie eine andere Bibliothek.</translation>
    </message>
    <message>
        <source>The library %1 is read-only. Choose a library you can write to.</source>
        <translation>Die Bibliothek %1 ist schreibgeschützt. Wählen Sie eine Bibliothek, in die Sie schreiben können.</translation>
    </message>
    <message>
        <source>%1 is not a MotionDex library, or it is damaged (it is not an SQLite file). It was left unchanged; choose another library.</source>
        <translation>%1 ist keine MotionDex-Bibliothek oder ist beschädigt (keine SQLite-Datei). Sie blieb unverändert; wählen Sie eine andere Bibliothek.</translation>
    </message>
    <message>
        <source>The library %1 is damaged (%2). Choose another library.</source>
        <translation>Die Bibliothek %1 ist beschädigt (%2). Wählen Sie eine andere Bibliothek.</translation>
    </message>
    <message>
        <source>The library %1 cannot be used: %2</source>
        <translation>Die Bibliothek %1 kann nicht verwendet werden: %2</translation>
    </message>
    <message>
        <source>%1 is not a file. Choose a library file.</source>
        <translation>%1 ist keine Datei. Wählen Sie eine Bibliotheksdatei.</translation>
    </message>
    <message>
        <source>The library %1 is read-only: it can be searched but not changed.</source>
        <translation>Die Bibliothek %1 ist schreibgeschützt: Sie kann durchsucht, aber nicht geändert werden.</translation>
    </message>
    <message>
        <source>Opening the server library %1 needs the PostgreSQL driver of Qt SQL (the Debian package libqt6sql6-psql), which is not installed.</source>
        <translation>Zum Öffnen der Server-Bibliothek %1 wird der PostgreSQL-Treiber von Qt SQL benötigt (Debian-Paket libqt6sql6-psql), der nicht installiert ist.</translation>
    </message>
    <message>
        <source>The server of %1 accepts only reads (a standby or a read-only database): the library can be searched and practised, not changed.</source>
        <translation>Der Server von %1 erlaubt nur Lesezugriffe (ein Standby-Server oder eine schreibgeschützte Datenbank): Die Bibliothek kann durchsucht und zum Üben genutzt, aber nicht geändert werden.</translation>
    </message>
    <message>
        <source>The role %1 may not change the library %2 (it lacks the right to insert, update or delete): it can be searched and practised, not changed. Ask the server&apos;s administrator for write access.</source>
        <translation>Die Rolle %1 darf die Bibliothek %2 nicht ändern (ihr fehlt das Recht zum Einfügen, Ändern oder Löschen): Sie kann durchsucht und zum Üben genutzt, aber nicht geändert werden. Bitten Sie die Administration des Servers um Schreibrechte.</translation>
    </message>
    <message>
        <source>The library %1 is empty and read-only.</source>
        <translation>Die Bibliothek %1 ist leer und schreibgeschützt.</translation>
    </message>
    <message>
        <source>The library %1 needs upgrading but is read-only.</source>
        <translation>Die Bibliothek %1 muss aktualisiert werden, ist aber schreibgeschützt.</translation>
    </message>
    <message>
        <source>%1 is not a MotionDex library (it holds the tables %2). It was left unchanged; choose another library.</source>
        <translation>%1 ist keine MotionDex-Bibliothek (sie enthält die Tabellen %2). Sie blieb unverändert; wählen Sie eine andere Bibliothek.</translation>
    </message>
    <message>
        <source>%1 is not a MotionDex library (it has no schema version). It was left unchanged.</source>
        <translation>%1 ist keine MotionDex-Bibliothek (sie hat keine Schemaversion). Sie blieb unverändert.</translation>
    </message>
    <message>
        <source>The library %1 is damaged: its schema version &quot;%2&quot; is not a number. It was left unchanged.</source>
        <translation>Die Bibliothek %1 ist beschädigt: Ihre Schemaversion „%2“ ist keine Zahl. Sie blieb unverändert.</translation>
    </message>
    <message>
        <source>The library %1 was written by a newer MotionDex (schema %2; this version reads up to %3). It was left unchanged.</source>
        <translation>Die Bibliothek %1 wurde von einem neueren MotionDex geschrieben (Schema %2; diese Version liest bis %3). Sie blieb unverändert.</translation>
    </message>
    <message>
        <source>The connection to the server of %1 was lost and could not be made again: %2</source>
        <translation>Die Verbindung zum Server von %1 ist abgebrochen und konnte nicht wiederhergestellt werden: %2</translation>
    </message>
    <message>
        <source>The connection to the server of %1 was lost and is back.</source>
        <translation>Die Verbindung zum Server von %1 war unterbrochen und besteht wieder.</translation>
    </message>
    <message>
        <source>Take %1 is no longer in the library.</source>
        <translation>Aufnahme %1 ist nicht mehr in der Bibliothek.</translation>
    </message>
    <message>
        <source>Take %1 cannot be read: %2.</source>
        <translation>Aufnahme %1 kann nicht gelesen werden: %2.</translation>
    </message>
    <message>
        <source>The library&apos;s &quot;%1&quot; setting is unreadable (%2).</source>
        <translation>Die Einstellung „%1“ der Bibliothek ist nicht lesbar (%2).</translation>
    </message>
    <message>
        <source>SQLite: %1</source>
        <translation>SQLite: %1</translation>
    </message>
</context>
<context>
    <name>motiondex::LibraryWorker</name>
    <message>
        <source>The library&apos;s index parameters are unreadable (%1); the defaults are used.</source>
        <translation>Die Indexparameter der Bibliothek sind nicht lesbar (%1); es werden die Standardwerte verwendet.</translation>
    </message>
    <message>
        <source>take %1: %2</source>
        <translation>Aufnahme %1: %2</translation>
    </message>
    <message numerus="yes">
        <source>%n take(s) of %1 are damaged and left out of the index; the others opened.</source>
        <translation>
            <numerusform>%n Aufnahme von %1 ist beschädigt und bleibt außerhalb des Index; die übrigen wurden geöffnet.</numerusform>
            <numerusform>%n Aufnahmen von %1 sind beschädigt und bleiben außerhalb des Index; die übrigen wurden geöffnet.</numerusform>
        </translation>
    </message>
    <message>
        <source>damaged: %1</source>
        <translation>beschädigt: %1</translation>
    </message>
    <message>
        <source>its channels, %1, are not the library&apos;s, %2</source>
        <translation>ihre Kanäle, %1, sind nicht die der Bibliothek, %2</translation>
    </message>
    <message>
        <source>no longer in the library</source>
        <translation>nicht mehr in der Bibliothek</translation>
    </message>
    <message>
        <source>waiting for the index to be rebuilt</source>
        <translation>wartet auf den Neuaufbau des Index</translation>
    </message>
    <message>
        <source>No library is open.</source>
        <translation>Keine Bibliothek geöffnet.</translation>
    </message>
    <message>
        <source>These takes are body capture: the library&apos;s input normalisation is set to &quot;%1&quot;, which measured best for body capture (docs/results.md). Change it on the Tuning tab.</source>
        <translation>Diese Aufnahmen stammen aus Motion Capture des Körpers: Die Eingangsnormalisierung der Bibliothek wird auf „%1“ gesetzt, was bei Körperaufnahmen am besten abschnitt (docs/results.md). Sie können das im Tab „Feinabstimmung“ ändern.</translation>
    </message>
    <message>
        <source>not stored: %1</source>
        <translation>nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>not imported: the import stopped because the library could not be written (%1)</source>
        <translation>nicht importiert: Der Import wurde abgebrochen, weil die Bibliothek nicht geschrieben werden konnte (%1)</translation>
    </message>
    <message>
        <source>refused: it has %1; the library&apos;s takes have %2</source>
        <translation>abgelehnt: Sie hat %1; die Aufnahmen der Bibliothek haben %2</translation>
    </message>
    <message>
        <source>Take %1 cannot come back: %2.</source>
        <translation>Aufnahme %1 kann nicht wiederhergestellt werden: %2.</translation>
    </message>
    <message>
        <source>The index could not be rebuilt: %1</source>
        <translation>Der Index konnte nicht neu aufgebaut werden: %1</translation>
    </message>
    <message>
        <source>The index statistics stored in the library did not match its takes (%1); they were derived again.</source>
        <translation>Die in der Bibliothek gespeicherten Indexstatistiken passten nicht zu ihren Aufnahmen (%1); sie wurden neu abgeleitet.</translation>
    </message>
    <message>
        <source>The index&apos;s statistics could not be saved: %1</source>
        <translation>Die Statistiken des Index konnten nicht gespeichert werden: %1</translation>
    </message>
    <message>
        <source>%1 could not be written: %2</source>
        <translation>%1 konnte nicht geschrieben werden: %2</translation>
    </message>
    <message numerus="yes">
        <source>Exported %n take(s) to %1</source>
        <translation>
            <numerusform>%n Aufnahme nach %1 exportiert</numerusform>
            <numerusform>%n Aufnahmen nach %1 exportiert</numerusform>
        </translation>
    </message>
    <message>
        <source>the derivation stored in the library did not match its takes when it was opened (%1); it has been derived again</source>
        <translation>die in der Bibliothek gespeicherte Ableitung passte beim Öffnen nicht zu ihren Aufnahmen (%1); sie wurde neu abgeleitet</translation>
    </message>
    <message>
        <source>no derivation (the library has no indexable take)</source>
        <translation>keine Ableitung (die Bibliothek hat keine indizierbare Aufnahme)</translation>
    </message>
    <message>
        <source>no derivation stored yet</source>
        <translation>noch keine Ableitung gespeichert</translation>
    </message>
    <message>
        <source>the stored derivation is unreadable: %1</source>
        <translation>die gespeicherte Ableitung ist nicht lesbar: %1</translation>
    </message>
    <message>
        <source>the stored derivation is out of date (it covers %1 takes; %2 are indexable now); it is re-derived when the library is next opened or changed</source>
        <translation>die gespeicherte Ableitung ist veraltet (sie umfasst %1 Aufnahmen; jetzt sind %2 indizierbar); sie wird beim nächsten Öffnen oder Ändern der Bibliothek neu abgeleitet</translation>
    </message>
    <message numerus="yes">
        <source>the stored derivation matches the takes (%n take(s))</source>
        <translation>
            <numerusform>die gespeicherte Ableitung passt zu den Aufnahmen (%n Aufnahme)</numerusform>
            <numerusform>die gespeicherte Ableitung passt zu den Aufnahmen (%n Aufnahmen)</numerusform>
        </translation>
    </message>
    <message>
        <source>the stored derivation does not match the takes: %1</source>
        <translation>die gespeicherte Ableitung passt nicht zu den Aufnahmen: %1</translation>
    </message>
    <message>
        <source>the index cannot be derived: %1</source>
        <translation>der Index kann nicht abgeleitet werden: %1</translation>
    </message>
    <message>
        <source>There is no query result to export yet.</source>
        <translation>Es gibt noch kein Abfrageergebnis zum Exportieren.</translation>
    </message>
    <message>
        <source>Changes made on other workstations will not show until the library is opened again: %1</source>
        <translation>Änderungen an anderen Arbeitsplätzen erscheinen erst, wenn die Bibliothek erneut geöffnet wird: %1</translation>
    </message>
    <message>
        <source>being read from the library</source>
        <translation>wird aus der Bibliothek gelesen</translation>
    </message>
    <message>
        <source>The changes made on another workstation could not be read: %1</source>
        <translation>Die Änderungen eines anderen Arbeitsplatzes konnten nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>the lessons changed</source>
        <translation>die Lektionen wurden geändert</translation>
    </message>
    <message numerus="yes">
        <source>%n take(s) added</source>
        <translation>
            <numerusform>%n Aufnahme hinzugefügt</numerusform>
            <numerusform>%n Aufnahmen hinzugefügt</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n removed</source>
        <translation>
            <numerusform>%n entfernt</numerusform>
            <numerusform>%n entfernt</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n relabelled</source>
        <translation>
            <numerusform>%n neu bezeichnet</numerusform>
            <numerusform>%n neu bezeichnet</numerusform>
        </translation>
    </message>
    <message>
        <source>Another workstation changed the library: %1.</source>
        <translation>Ein anderer Arbeitsplatz hat die Bibliothek geändert: %1.</translation>
    </message>
    <message>
        <source>%1: the library has no indexed take to judge it against</source>
        <translation>%1: Die Bibliothek hat keine indizierte Aufnahme, mit der sich die Datei vergleichen ließe</translation>
    </message>
    <message>
        <source>%1: take %2 of &quot;%3&quot; could not be read: %4</source>
        <translation>%1: Aufnahme %2 von „%3“ konnte nicht gelesen werden: %4</translation>
    </message>
    <message>
        <source>The earlier comparisons could not be read: %1</source>
        <translation>Die früheren Vergleiche konnten nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>Not kept in the library&apos;s history: %1</source>
        <translation>Nicht im Verlauf der Bibliothek aufbewahrt: %1</translation>
    </message>
    <message>
        <source>Kept in the library&apos;s history: the first comparison with these references.</source>
        <translation>Im Verlauf der Bibliothek aufbewahrt: der erste Vergleich mit diesen Referenzen.</translation>
    </message>
    <message numerus="yes">
        <source>Kept in the library&apos;s history, after %n earlier comparison(s) with these references.</source>
        <translation>
            <numerusform>Im Verlauf der Bibliothek aufbewahrt, nach %n früheren Vergleich mit diesen Referenzen.</numerusform>
            <numerusform>Im Verlauf der Bibliothek aufbewahrt, nach %n früheren Vergleichen mit diesen Referenzen.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Kept in the library&apos;s history in place of the earlier comparison of this file, after %n other comparison(s) with these references.</source>
        <translation>
            <numerusform>Im Verlauf der Bibliothek anstelle des früheren Vergleichs dieser Datei aufbewahrt, nach %n anderen Vergleich mit diesen Referenzen.</numerusform>
            <numerusform>Im Verlauf der Bibliothek anstelle des früheren Vergleichs dieser Datei aufbewahrt, nach %n anderen Vergleichen mit diesen Referenzen.</numerusform>
        </translation>
    </message>
    <message>
        <source>The library&apos;s lessons could not be read: %1</source>
        <translation>Die Lektionen der Bibliothek konnten nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>Exported %1 to %2</source>
        <translation>%1 nach %2 exportiert</translation>
    </message>
</context>
<context>
    <name>motiondex::LivePlot</name>
    <message>
        <source>seconds</source>
        <translation>Sekunden</translation>
    </message>
    <message>
        <source>Channels shown in the plot</source>
        <translation>Im Diagramm gezeigte Kanäle</translation>
    </message>
    <message>
        <source>Plot of the %1</source>
        <translation>Diagramm der %1</translation>
    </message>
    <message>
        <source>The channels of the %1 over time</source>
        <translation>Die Kanäle der %1 im Zeitverlauf</translation>
    </message>
    <message>
        <source>Channels of the %1</source>
        <translation>Kanäle der %1</translation>
    </message>
    <message>
        <source>Channels of the %1: untick a channel to hide it in the plot; each name has its line&apos;s colour</source>
        <translation>Kanäle der %1: Entfernen Sie das Häkchen eines Kanals, um ihn im Diagramm auszublenden; jeder Name hat die Farbe seiner Linie</translation>
    </message>
</context>
<context>
    <name>motiondex::MainWindow</name>
    <message>
        <source>MotionDex</source>
        <translation>MotionDex</translation>
    </message>
    <message>
        <source>&amp;Library</source>
        <translation>Bib&amp;liothek</translation>
    </message>
    <message>
        <source>&amp;Record &amp;&amp; match</source>
        <translation>Au&amp;fzeichnung &amp;&amp; Abgleich</translation>
    </message>
    <message>
        <source>&amp;Traversal trace</source>
        <translation>&amp;Suchpfad</translation>
    </message>
    <message>
        <source>T&amp;uning</source>
        <translation>Feinabs&amp;timmung</translation>
    </message>
    <message>
        <source>The takes of the open library: import, label, select, match and replay them (Alt+L)</source>
        <translation>Die Aufnahmen der geöffneten Bibliothek: importieren, bezeichnen, auswählen, abgleichen und wiedergeben (Alt+L)</translation>
    </message>
    <message>
        <source>A live source (a glove or a replay), the live match list and verdict; record, trim and enroll takes (Alt+R)</source>
        <translation>Eine Live-Quelle (ein Handschuh oder eine Wiedergabe), die Live-Trefferliste und das Urteil; Aufnahmen aufzeichnen, zuschneiden und einlernen (Alt+F)</translation>
    </message>
    <message>
        <source>How the last query went down the index tree: candidates per level and why a take was pruned (Alt+T)</source>
        <translation>Wie die letzte Abfrage den Indexbaum hinabging: Kandidaten je Ebene und warum eine Aufnahme verworfen wurde (Alt+S)</translation>
    </message>
    <message>
        <source>The index parameters of this library (ε, δ, levels, verdict false-accept rate) and the sweeps that chart their effect (Alt+U)</source>
        <translation>Die Indexparameter dieser Bibliothek (ε, δ, Ebenen, Falschakzeptanzrate des Urteils) und die Parameterdurchläufe, die ihre Wirkung zeigen (Alt+T)</translation>
    </message>
    <message>
        <source>Views</source>
        <translation>Ansichten</translation>
    </message>
    <message>
        <source>Enroll &quot;%1&quot;</source>
        <translation>„%1“ einlernen</translation>
    </message>
    <message>
        <source>Parameters stored in the library; rebuilding its index.</source>
        <translation>Parameter in der Bibliothek gespeichert; ihr Index wird neu aufgebaut.</translation>
    </message>
    <message>
        <source>Trying δ and ε on the library for %1% recall…</source>
        <translation>δ und ε werden auf der Bibliothek für %1 % Recall erprobt…</translation>
    </message>
    <message>
        <source>■ Stop recording</source>
        <translation>■ Aufzeichnung beenden</translation>
    </message>
    <message>
        <source>● Record</source>
        <translation>● Aufzeichnen</translation>
    </message>
    <message>
        <source>No library</source>
        <translation>Keine Bibliothek</translation>
    </message>
    <message>
        <source>Messages</source>
        <translation>Meldungen</translation>
    </message>
    <message>
        <source>What MotionDex did and what went wrong, newest last (View ▸ Messages, Ctrl+Shift+M)</source>
        <translation>Was MotionDex getan hat und was schiefging, neueste zuletzt (Ansicht ▸ Meldungen, Strg+Umschalt+M)</translation>
    </message>
    <message>
        <source>Show or hide the message log (Ctrl+Shift+M)</source>
        <translation>Meldungsprotokoll ein- oder ausblenden (Strg+Umschalt+M)</translation>
    </message>
    <message>
        <source>Show or hide the message log</source>
        <translation>Meldungsprotokoll ein- oder ausblenden</translation>
    </message>
    <message>
        <source>&amp;New library…</source>
        <translation>&amp;Neue Bibliothek…</translation>
    </message>
    <message>
        <source>Create an empty library</source>
        <translation>Eine leere Bibliothek anlegen</translation>
    </message>
    <message>
        <source>&amp;Open library…</source>
        <translation>Bibliothek ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open another library</source>
        <translation>Eine andere Bibliothek öffnen</translation>
    </message>
    <message>
        <source>Import files…</source>
        <translation>Dateien importieren…</translation>
    </message>
    <message>
        <source>Import take files into the library</source>
        <translation>Aufnahmedateien in die Bibliothek importieren</translation>
    </message>
    <message>
        <source>Import folder…</source>
        <translation>Ordner importieren…</translation>
    </message>
    <message>
        <source>Import every take file in a folder</source>
        <translation>Jede Aufnahmedatei eines Ordners importieren</translation>
    </message>
    <message>
        <source>Import &amp;options…</source>
        <translation>Import&amp;optionen…</translation>
    </message>
    <message>
        <source>Reader options of the next imports</source>
        <translation>Leseoptionen für die nächsten Importe</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Exportieren…</translation>
    </message>
    <message>
        <source>Export the selected takes as CSV or JSON</source>
        <translation>Die ausgewählten Aufnahmen als CSV oder JSON exportieren</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>Quit MotionDex</source>
        <translation>MotionDex beenden</translation>
    </message>
    <message>
        <source>Relabel…</source>
        <translation>Neu bezeichnen…</translation>
    </message>
    <message>
        <source>Give the selected takes one label</source>
        <translation>Den ausgewählten Aufnahmen eine gemeinsame Bezeichnung geben</translation>
    </message>
    <message>
        <source>Rename a &amp;label…</source>
        <translation>Bezeichnung &amp;umbenennen…</translation>
    </message>
    <message>
        <source>Give every take of a label another one (merge two spellings)</source>
        <translation>Allen Aufnahmen einer Bezeichnung eine andere geben (zwei Schreibweisen zusammenführen)</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Delete the selected takes (undoable)</source>
        <translation>Die ausgewählten Aufnahmen löschen (rückgängig machbar)</translation>
    </message>
    <message>
        <source>&amp;Find</source>
        <translation>&amp;Suchen</translation>
    </message>
    <message>
        <source>Search the library</source>
        <translation>Bibliothek durchsuchen</translation>
    </message>
    <message>
        <source>Start source</source>
        <translation>Quelle starten</translation>
    </message>
    <message>
        <source>Start or stop the source</source>
        <translation>Quelle starten oder stoppen</translation>
    </message>
    <message>
        <source>Start or stop recording</source>
        <translation>Aufzeichnung starten oder beenden</translation>
    </message>
    <message>
        <source>Match</source>
        <translation>Abgleichen</translation>
    </message>
    <message>
        <source>Match the selected take against the library</source>
        <translation>Die ausgewählte Aufnahme mit der Bibliothek abgleichen</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Wiedergeben</translation>
    </message>
    <message>
        <source>Replay the selected take as a live source</source>
        <translation>Die ausgewählte Aufnahme als Live-Quelle wiedergeben</translation>
    </message>
    <message>
        <source>&amp;Rebuild</source>
        <translation>&amp;Neu aufbauen</translation>
    </message>
    <message>
        <source>Derive the index again from every take</source>
        <translation>Den Index aus allen Aufnahmen neu ableiten</translation>
    </message>
    <message>
        <source>Run &amp;sweep…</source>
        <translation>&amp;Parameterdurchlauf…</translation>
    </message>
    <message>
        <source>Chart pruning and recall against ε and levels</source>
        <translation>Verwerfungsrate und Recall über ε und Ebenen darstellen</translation>
    </message>
    <message>
        <source>&amp;User guide</source>
        <translation>&amp;Benutzerhandbuch</translation>
    </message>
    <message>
        <source>Open the user guide: a first session, step by step, and what Ψ and the verdict mean</source>
        <translation>Benutzerhandbuch öffnen: eine erste Sitzung Schritt für Schritt und was Ψ und das Urteil bedeuten</translation>
    </message>
    <message>
        <source>Click a control to see what it does (%1)</source>
        <translation>Klicken Sie auf ein Bedienelement, um zu sehen, was es tut (%1)</translation>
    </message>
    <message>
        <source>Click a control to see what it does</source>
        <translation>Klicken Sie auf ein Bedienelement, um zu sehen, was es tut</translation>
    </message>
    <message>
        <source>&amp;Welcome</source>
        <translation>&amp;Willkommen</translation>
    </message>
    <message>
        <source>Show the first-start welcome again: the demo library and your own</source>
        <translation>Die Begrüßung des ersten Starts erneut zeigen: die Demo-Bibliothek und Ihre eigene</translation>
    </message>
    <message>
        <source>&amp;About MotionDex</source>
        <translation>Über &amp;MotionDex</translation>
    </message>
    <message>
        <source>Version, method, licence (MIT) and the libraries MotionDex uses</source>
        <translation>Version, Verfahren, Lizenz (MIT) und die von MotionDex verwendeten Bibliotheken</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>The version and licence of Qt</source>
        <translation>Version und Lizenz von Qt</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>Open one of the libraries opened last</source>
        <translation>Eine der zuletzt geöffneten Bibliotheken öffnen</translation>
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
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <source>Undo the last change to the library (%1)</source>
        <translation>Letzte Änderung an der Bibliothek rückgängig machen (%1)</translation>
    </message>
    <message>
        <source>Redo the change just undone (%1)</source>
        <translation>Die gerade rückgängig gemachte Änderung wiederherstellen (%1)</translation>
    </message>
    <message>
        <source>Redo the change just undone</source>
        <translation>Die gerade rückgängig gemachte Änderung wiederherstellen</translation>
    </message>
    <message>
        <source>&amp;Capture</source>
        <translation>Auf&amp;nahme</translation>
    </message>
    <message>
        <source>&amp;Index</source>
        <translation>&amp;Index</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>Stop source</source>
        <translation>Quelle stoppen</translation>
    </message>
    <message>
        <source>%1 — MotionDex</source>
        <translation>%1 — MotionDex</translation>
    </message>
    <message>
        <source>Opening…</source>
        <translation>Wird geöffnet…</translation>
    </message>
    <message>
        <source>index rebuild failed</source>
        <translation>Neuaufbau des Index fehlgeschlagen</translation>
    </message>
    <message>
        <source>Storing…</source>
        <translation>Wird gespeichert…</translation>
    </message>
    <message>
        <source>Reading %1</source>
        <translation>%1 wird gelesen</translation>
    </message>
    <message>
        <source>take &quot;%1&quot;</source>
        <translation>Aufnahme „%1“</translation>
    </message>
    <message numerus="yes">
        <source>Opened %1 (%n take(s))</source>
        <translation>
            <numerusform>%1 geöffnet (%n Aufnahme)</numerusform>
            <numerusform>%1 geöffnet (%n Aufnahmen)</numerusform>
        </translation>
    </message>
    <message>
        <source>First start: creating the demo library of synthetic glove gestures.</source>
        <translation>Erster Start: Die Demo-Bibliothek mit synthetischen Handschuhgesten wird angelegt.</translation>
    </message>
    <message>
        <source>Library cannot be opened</source>
        <translation>Bibliothek kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Open another…</source>
        <translation>Andere öffnen…</translation>
    </message>
    <message>
        <source>Create new…</source>
        <translation>Neu anlegen…</translation>
    </message>
    <message>
        <source>Use default library</source>
        <translation>Standardbibliothek verwenden</translation>
    </message>
    <message>
        <source>MotionDex libraries (*.motiondex *.sqlite *.db);;All files (*)</source>
        <translation>MotionDex-Bibliotheken (*.motiondex *.sqlite *.db);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>New library</source>
        <translation>Neue Bibliothek</translation>
    </message>
    <message>
        <source>Open library</source>
        <translation>Bibliothek öffnen</translation>
    </message>
    <message>
        <source>Open the library %1</source>
        <translation>Bibliothek %1 öffnen</translation>
    </message>
    <message>
        <source>Import folder</source>
        <translation>Ordner importieren</translation>
    </message>
    <message>
        <source>Import takes</source>
        <translation>Aufnahmen importieren</translation>
    </message>
    <message>
        <source>The library is read-only: nothing can be imported into it.</source>
        <translation>Die Bibliothek ist schreibgeschützt: Es kann nichts in sie importiert werden.</translation>
    </message>
    <message>
        <source>No library is open.</source>
        <translation>Keine Bibliothek geöffnet.</translation>
    </message>
    <message>
        <source>Importing…</source>
        <translation>Wird importiert…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Import</source>
        <translation>Import</translation>
    </message>
    <message>
        <source>No writable library is open: the take was not enrolled.</source>
        <translation>Keine beschreibbare Bibliothek geöffnet: Die Aufnahme wurde nicht eingelernt.</translation>
    </message>
    <message numerus="yes">
        <source>Import %n take(s)</source>
        <translation>
            <numerusform>%n Aufnahme importieren</numerusform>
            <numerusform>%n Aufnahmen importieren</numerusform>
        </translation>
    </message>
    <message>
        <source>Import report</source>
        <translation>Importbericht</translation>
    </message>
    <message>
        <source>Select the takes to export first.</source>
        <translation>Wählen Sie zuerst die zu exportierenden Aufnahmen aus.</translation>
    </message>
    <message>
        <source>Export takes</source>
        <translation>Aufnahmen exportieren</translation>
    </message>
    <message>
        <source>CSV (*.csv);;JSON (*.json)</source>
        <translation>CSV (*.csv);;JSON (*.json)</translation>
    </message>
    <message numerus="yes">
        <source>Deleted %n take(s); Edit ▸ Undo brings them back.</source>
        <translation>
            <numerusform>%n Aufnahme gelöscht; Bearbeiten ▸ Rückgängig holt sie zurück.</numerusform>
            <numerusform>%n Aufnahmen gelöscht; Bearbeiten ▸ Rückgängig holt sie zurück.</numerusform>
        </translation>
    </message>
    <message>
        <source>Relabel</source>
        <translation>Neu bezeichnen</translation>
    </message>
    <message numerus="yes">
        <source>Label for %n take(s):</source>
        <translation>
            <numerusform>Bezeichnung für %n Aufnahme:</numerusform>
            <numerusform>Bezeichnung für %n Aufnahmen:</numerusform>
        </translation>
    </message>
    <message>
        <source>Rename a label</source>
        <translation>Bezeichnung umbenennen</translation>
    </message>
    <message>
        <source>Label:</source>
        <translation>Bezeichnung:</translation>
    </message>
    <message>
        <source>Every take of &quot;%1&quot; becomes:</source>
        <translation>Jede Aufnahme von „%1“ wird zu:</translation>
    </message>
    <message>
        <source>Rename &quot;%1&quot; to &quot;%2&quot;</source>
        <translation>„%1“ in „%2“ umbenennen</translation>
    </message>
    <message>
        <source>Replay a take</source>
        <translation>Aufnahme wiedergeben</translation>
    </message>
    <message>
        <source>The sweep needs a library of at least two takes.</source>
        <translation>Der Parameterdurchlauf braucht eine Bibliothek mit mindestens zwei Aufnahmen.</translation>
    </message>
    <message>
        <source>Rebuilding the index for each ε and level count…</source>
        <translation>Index wird für jedes ε und jede Ebenenanzahl neu aufgebaut…</translation>
    </message>
    <message>
        <source>Sweep</source>
        <translation>Parameterdurchlauf</translation>
    </message>
    <message>
        <source>&amp;Practice</source>
        <translation>Üb&amp;ung</translation>
    </message>
    <message>
        <source>Co&amp;mpare</source>
        <translation>&amp;Vergleich</translation>
    </message>
    <message>
        <source>A new recording against one label&apos;s reference takes (a patient&apos;s reference walks): the verdict over time and how far each channel lies from the references, and the report (Alt+M)</source>
        <translation>Eine neue Aufzeichnung gegenüber den Referenzaufnahmen einer Bezeichnung (den Referenzgängen eines Patienten): das Urteil im Zeitverlauf, wie weit jeder Kanal von den Referenzen entfernt liegt, und der Bericht (Alt+V)</translation>
    </message>
    <message>
        <source>The six views of MotionDex; Ctrl+Tab moves to the next</source>
        <translation>Die sechs Ansichten von MotionDex; Strg+Tab wechselt zur nächsten</translation>
    </message>
    <message>
        <source>recording %1</source>
        <translation>Aufzeichnung %1</translation>
    </message>
    <message>
        <source>Written.</source>
        <translation>Geschrieben.</translation>
    </message>
    <message>
        <source>Open &amp;server library…</source>
        <translation>&amp;Server-Bibliothek öffnen…</translation>
    </message>
    <message>
        <source>Open a library shared on a PostgreSQL server</source>
        <translation>Eine auf einem PostgreSQL-Server geteilte Bibliothek öffnen</translation>
    </message>
    <message>
        <source>Export &amp;matches…</source>
        <translation>&amp;Treffer exportieren…</translation>
    </message>
    <message>
        <source>Save the current matches, their Ψ and the verdict as CSV or JSON</source>
        <translation>Die aktuellen Treffer, ihr Ψ und das Urteil als CSV oder JSON speichern</translation>
    </message>
    <message>
        <source>Export &amp;trace…</source>
        <translation>Such&amp;pfad exportieren…</translation>
    </message>
    <message>
        <source>Save the current query&apos;s per-level tree trace as CSV or JSON</source>
        <translation>Den Suchpfad der aktuellen Abfrage durch den Baum, je Ebene, als CSV oder JSON speichern</translation>
    </message>
    <message>
        <source>Add to a le&amp;sson…</source>
        <translation>Zu einer &amp;Lektion hinzufügen…</translation>
    </message>
    <message>
        <source>Put the signs of the selected takes in a lesson (the Practice tab&apos;s lessons)</source>
        <translation>Die Gebärden der ausgewählten Aufnahmen in eine Lektion aufnehmen (die Lektionen des Tabs „Übung“)</translation>
    </message>
    <message>
        <source>Remove from a lesso&amp;n…</source>
        <translation>Aus einer Lektio&amp;n entfernen…</translation>
    </message>
    <message>
        <source>Take the signs of the selected takes out of a lesson</source>
        <translation>Die Gebärden der ausgewählten Aufnahmen aus einer Lektion herausnehmen</translation>
    </message>
    <message>
        <source>View in 3-D</source>
        <translation>In 3D ansehen</translation>
    </message>
    <message>
        <source>Play the selected takes in 3-D, side by side and in step</source>
        <translation>Die ausgewählten Aufnahmen in 3D abspielen, nebeneinander und im Gleichschritt</translation>
    </message>
    <message>
        <source>Undo the last change to the library: an import, an enroll, a relabel, a delete or a lesson&apos;s signs</source>
        <translation>Die letzte Änderung an der Bibliothek rückgängig machen: einen Import, ein Einlernen, ein Neubezeichnen, ein Löschen oder die Gebärden einer Lektion</translation>
    </message>
    <message>
        <source>Match a take or start a source first: there is no query result to export.</source>
        <translation>Gleichen Sie zuerst eine Aufnahme ab oder starten Sie eine Quelle: Es gibt kein Abfrageergebnis zum Exportieren.</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <source>Select the takes of the signs to put in a lesson first (Library tab).</source>
        <translation>Wählen Sie zuerst die Aufnahmen der Gebärden aus, die in eine Lektion sollen (Tab „Bibliothek“).</translation>
    </message>
    <message>
        <source>Add to a lesson</source>
        <translation>Zu einer Lektion hinzufügen</translation>
    </message>
    <message numerus="yes">
        <source>Lesson for %n sign(s): %1</source>
        <translation>
            <numerusform>Lektion für %n Gebärde: %1</numerusform>
            <numerusform>Lektion für %n Gebärden: %1</numerusform>
        </translation>
    </message>
    <message>
        <source> …</source>
        <translation> …</translation>
    </message>
    <message>
        <source>Not added: %1.</source>
        <translation>Nicht hinzugefügt: %1.</translation>
    </message>
    <message>
        <source>The lesson &quot;%1&quot; has these signs already.</source>
        <translation>Die Lektion „%1“ enthält diese Gebärden bereits.</translation>
    </message>
    <message numerus="yes">
        <source>Add %n sign(s) to the lesson &quot;%1&quot;</source>
        <translation>
            <numerusform>%n Gebärde zur Lektion „%1“ hinzufügen</numerusform>
            <numerusform>%n Gebärden zur Lektion „%1“ hinzufügen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The lesson &quot;%1&quot; has %n sign(s); choose it on the Practice tab.</source>
        <translation>
            <numerusform>Die Lektion „%1“ hat %n Gebärde; wählen Sie sie im Tab „Übung“.</numerusform>
            <numerusform>Die Lektion „%1“ hat %n Gebärden; wählen Sie sie im Tab „Übung“.</numerusform>
        </translation>
    </message>
    <message>
        <source>None of the selected takes&apos; signs is in a lesson.</source>
        <translation>Keine Gebärde der ausgewählten Aufnahmen ist in einer Lektion.</translation>
    </message>
    <message>
        <source>Remove from a lesson</source>
        <translation>Aus einer Lektion entfernen</translation>
    </message>
    <message numerus="yes">
        <source>Take %n sign(s) out of the lesson:</source>
        <translation>
            <numerusform>%n Gebärde aus der Lektion herausnehmen:</numerusform>
            <numerusform>%n Gebärden aus der Lektion herausnehmen:</numerusform>
        </translation>
    </message>
    <message>
        <source>Remove the lesson &quot;%1&quot;</source>
        <translation>Lektion „%1“ entfernen</translation>
    </message>
    <message numerus="yes">
        <source>Take %n sign(s) out of the lesson &quot;%1&quot;</source>
        <translation>
            <numerusform>%n Gebärde aus der Lektion „%1“ herausnehmen</numerusform>
            <numerusform>%n Gebärden aus der Lektion „%1“ herausnehmen</numerusform>
        </translation>
    </message>
    <message>
        <source>The lesson &quot;%1&quot; had no other sign and is gone; Edit ▸ Undo brings it back.</source>
        <translation>Die Lektion „%1“ hatte keine andere Gebärde und wurde entfernt; Bearbeiten ▸ Rückgängig holt sie zurück.</translation>
    </message>
    <message numerus="yes">
        <source>The lesson &quot;%1&quot; has %n sign(s) left.</source>
        <translation>
            <numerusform>Die Lektion „%1“ hat noch %n Gebärde.</numerusform>
            <numerusform>Die Lektion „%1“ hat noch %n Gebärden.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 takes are selected; the first %2 are shown side by side.</source>
        <translation>%1 Aufnahmen sind ausgewählt; die ersten %2 werden nebeneinander gezeigt.</translation>
    </message>
    <message>
        <source>A practice session: a target sign, the student&apos;s attempts graded against it (correct, wrong sign, close but not sure, not recognised) with the channels that were off, and the session&apos;s report (Alt+P)</source>
        <translation>Eine Übungssitzung: eine Zielgebärde, die daran gemessenen Versuche der lernenden Person (richtig, falsche Gebärde, nah, aber nicht sicher, nicht erkannt) mit den abweichenden Kanälen und der Bericht der Sitzung (Alt+U)</translation>
    </message>
    <message numerus="yes">
        <source>%1
… and %n more (Show Details).</source>
        <translation>
            <numerusform>%1
… und %n weitere (Details einblenden).</numerusform>
            <numerusform>%1
… und %n weitere (Details einblenden).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>motiondex::MatchModel</name>
    <message>
        <source>Rank: 1 is the take most like the motion</source>
        <translation>Rang: 1 ist die Aufnahme, die der Bewegung am ähnlichsten ist</translation>
    </message>
    <message>
        <source>The label of the matching take</source>
        <translation>Die Bezeichnung der gefundenen Aufnahme</translation>
    </message>
    <message>
        <source>Ψ (Psi), 0 to 1: how alike the two motions are. 1 is the same motion; values near 0 are unrelated. The verdict does not read Ψ alone: it compares the best label&apos;s Ψ with the best other label&apos;s, against thresholds calibrated on this library.</source>
        <translation>Ψ (Psi), 0 bis 1: wie ähnlich sich die beiden Bewegungen sind. 1 ist dieselbe Bewegung; Werte nahe 0 haben nichts miteinander zu tun. Das Urteil liest nicht Ψ allein: Es vergleicht das Ψ der besten Bezeichnung mit dem der besten anderen Bezeichnung, anhand von Schwellen, die auf dieser Bibliothek kalibriert sind.</translation>
    </message>
    <message>
        <source>The take&apos;s number in the library</source>
        <translation>Die Nummer der Aufnahme in der Bibliothek</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>Bezeichnung</translation>
    </message>
    <message>
        <source>Psi</source>
        <translation>Psi</translation>
    </message>
    <message>
        <source>Take</source>
        <translation>Aufnahme</translation>
    </message>
    <message>
        <source>DTW distance (dynamic time warping), the second opinion: Ψ&apos;s best few matches are compared with the motion frame by frame, and the nearest comes first. Smaller is closer; empty where it was not measured. Set how many on the Tuning tab.</source>
        <translation>DTW-Abstand (Dynamic Time Warping), die zweite Meinung: Die wenigen besten Treffer nach Ψ werden Bild für Bild mit der Bewegung verglichen, und der nächste kommt zuerst. Kleiner ist näher; leer, wo nicht gemessen. Wie viele, stellt der Tab „Feinabstimmung“ ein.</translation>
    </message>
    <message>
        <source>DTW</source>
        <translation>DTW</translation>
    </message>
</context>
<context>
    <name>motiondex::MotionPlayer</name>
    <message>
        <source>View in 3-D</source>
        <translation>3D-Ansicht</translation>
    </message>
    <message>
        <source>&amp;Play</source>
        <translation>Abs&amp;pielen</translation>
    </message>
    <message>
        <source>Play or pause</source>
        <translation>Abspielen oder anhalten</translation>
    </message>
    <message>
        <source>Plays every take on one clock (Space)</source>
        <translation>Spielt alle Aufnahmen nach einer gemeinsamen Uhr ab (Leertaste)</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <source>Where in the takes the views are; drag to seek</source>
        <translation>Wo in den Aufnahmen sich die Ansichten befinden; zum Springen ziehen</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>How fast the takes play against their frame rate</source>
        <translation>Wie schnell die Aufnahmen im Verhältnis zu ihrer Framerate laufen</translation>
    </message>
    <message>
        <source>take in 3-D</source>
        <translation>3D-Aufnahme</translation>
    </message>
    <message>
        <source>&lt;p&gt;The channels of the take chosen beside &lt;i&gt;Channels of&lt;/i&gt;, as the library stores them; the red line is the moment the views show. Press or drag in the plot to move there.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Die Kanäle der neben &lt;i&gt;Kanäle von&lt;/i&gt; gewählten Aufnahme, so wie die Bibliothek sie speichert; die rote Linie markiert den Moment, den die Ansichten zeigen. Klicken oder ziehen Sie im Diagramm, um dorthin zu springen.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Channels of</source>
        <translation>Kanäle von</translation>
    </message>
    <message>
        <source>Which take&apos;s channels the plot shows</source>
        <translation>Welche Aufnahme das Diagramm mit ihren Kanälen zeigt</translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>%1 wird gelesen…</translation>
    </message>
    <message>
        <source>Cannot be shown in 3-D: %1</source>
        <translation>Kann nicht in 3D gezeigt werden: %1</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
    <message>
        <source>%1 / %2 s</source>
        <translation>%1 / %2 s</translation>
    </message>
</context>
<context>
    <name>motiondex::MotionView</name>
    <message>
        <source>Drag to turn the view</source>
        <translation>Ziehen, um die Ansicht zu drehen</translation>
    </message>
    <message numerus="yes">
        <source>%1
frame %2 of %3 · %n point(s)</source>
        <translation>
            <numerusform>%1
Frame %2 von %3 · %n Punkt</numerusform>
            <numerusform>%1
Frame %2 von %3 · %n Punkte</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>motiondex::PracticePanel</name>
    <message>
        <source>correct</source>
        <translation>richtig</translation>
    </message>
    <message>
        <source>wrong sign</source>
        <translation>falsche Gebärde</translation>
    </message>
    <message>
        <source>not recognised</source>
        <translation>nicht erkannt</translation>
    </message>
    <message>
        <source>not graded</source>
        <translation>nicht bewertet</translation>
    </message>
    <message>
        <source>Target sign</source>
        <translation>Zielgebärde</translation>
    </message>
    <message>
        <source>The sign the student is asked to perform: each attempt is graded against its references</source>
        <translation>Die Gebärde, die die lernende Person ausführen soll: Jeder Versuch wird an ihren Referenzen gemessen</translation>
    </message>
    <message>
        <source>Ran&amp;dom target</source>
        <translation>&amp;Zufälliges Ziel</translation>
    </message>
    <message>
        <source>Random target</source>
        <translation>Zufälliges Ziel</translation>
    </message>
    <message>
        <source>Picks another sign of the library at random (a quiz)</source>
        <translation>Wählt zufällig eine andere Gebärde der Bibliothek (ein Quiz)</translation>
    </message>
    <message>
        <source>all signs</source>
        <translation>alle Gebärden</translation>
    </message>
    <message>
        <source>Lesson</source>
        <translation>Lektion</translation>
    </message>
    <message>
        <source>A lesson of the library (Edit ▸ Add to a lesson, Ctrl+L), or the beginning of its signs&apos; labels (&quot;lesson3_&quot;): the targets and the random quiz keep to its signs</source>
        <translation>Eine Lektion der Bibliothek (Bearbeiten ▸ Zu einer Lektion hinzufügen, Strg+L) oder der gemeinsame Anfang der Bezeichnungen ihrer Gebärden („lesson3_“): Die Ziele und das Zufallsquiz bleiben bei ihren Gebärden</translation>
    </message>
    <message>
        <source>student&apos;s name</source>
        <translation>Name der Person</translation>
    </message>
    <message>
        <source>Performer</source>
        <translation>Person</translation>
    </message>
    <message>
        <source>T&amp;arget:</source>
        <translation>Zi&amp;el:</translation>
    </message>
    <message>
        <source>Performer:</source>
        <translation>Person:</translation>
    </message>
    <message>
        <source>Lesson or label &amp;beginning:</source>
        <translation>Le&amp;ktion oder Bezeichnungsanfang:</translation>
    </message>
    <message>
        <source>&amp;Grade each recording made on this tab</source>
        <translation>Aufzeichnungen dieses Tabs be&amp;werten</translation>
    </message>
    <message>
        <source>Grade recordings</source>
        <translation>Aufzeichnungen bewerten</translation>
    </message>
    <message>
        <source>A recording made while this tab is shown (Capture ▸ Record) is graded as an attempt at the target</source>
        <translation>Eine Aufzeichnung, die entsteht, während dieser Tab angezeigt wird (Aufnahme ▸ Aufzeichnen), wird als Versuch an der Zielgebärde bewertet</translation>
    </message>
    <message>
        <source>Grade attempt file&amp;s…</source>
        <translation>Versu&amp;chsdateien bewerten…</translation>
    </message>
    <message>
        <source>Grade attempt files</source>
        <translation>Versuchsdateien bewerten</translation>
    </message>
    <message>
        <source>Grades take files (a replayed session, a student&apos;s recordings) against the target</source>
        <translation>Bewertet Aufnahmedateien (eine wiedergegebene Sitzung, Aufzeichnungen einer lernenden Person) gegenüber dem Ziel</translation>
    </message>
    <message>
        <source>Cut attempts from the live source by &amp;motion</source>
        <translation>Live-&amp;Quelle nach Bewegung in Versuche schneiden</translation>
    </message>
    <message>
        <source>Cut attempts by motion</source>
        <translation>Versuche nach Bewegung schneiden</translation>
    </message>
    <message>
        <source>While this tab is shown, each movement of the live source between pauses is an attempt and is graded, without pressing Record</source>
        <translation>Solange dieser Tab angezeigt wird, ist jede Bewegung der Live-Quelle zwischen zwei Pausen ein Versuch und wird bewertet, ohne dass Sie Aufzeichnen drücken müssen</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Cut attempts by motion&lt;/b&gt;: an attempt starts when the source moves faster than six of the library&apos;s channel spreads a second for 50 ms, and ends after a quarter of a second below half that. The speeds were chosen on Auslan sessions 1–5; on session 6, performed sign after sign with pauses, all 285 signs were found and nothing else (docs/results.md).&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Versuche nach Bewegung schneiden&lt;/b&gt;: Ein Versuch beginnt, wenn sich die Quelle 50 ms lang schneller als sechs Kanalstreuungen der Bibliothek pro Sekunde bewegt, und endet nach einer Viertelsekunde unterhalb der Hälfte davon. Die Geschwindigkeiten wurden anhand der Auslan-Sitzungen 1–5 gewählt; in Sitzung 6, Gebärde für Gebärde mit Pausen ausgeführt, wurden alle 285 Gebärden gefunden und nichts sonst (docs/results.md).&lt;/p&gt;</translation>
    </message>
    <message>
        <source> spreads/s</source>
        <translation> Streuungen/s</translation>
    </message>
    <message>
        <source>Speed that starts an attempt</source>
        <translation>Geschwindigkeit, die einen Versuch startet</translation>
    </message>
    <message>
        <source>An attempt starts when the source moves faster than this many of the library&apos;s channel spreads a second, and ends below half of it (lower: smaller movements count)</source>
        <translation>Ein Versuch beginnt, wenn sich die Quelle schneller als so viele Kanalstreuungen der Bibliothek pro Sekunde bewegt, und endet unterhalb der Hälfte davon (niedriger: kleinere Bewegungen zählen)</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Pause that ends an attempt</source>
        <translation>Pause, die einen Versuch beendet</translation>
    </message>
    <message>
        <source>An attempt ends once the source has been still this long (longer: a pause within a sign does not cut it in two)</source>
        <translation>Ein Versuch endet, sobald die Quelle so lange still war (länger: eine Pause innerhalb einer Gebärde teilt sie nicht in zwei)</translation>
    </message>
    <message>
        <source>starts above</source>
        <translation>beginnt über</translation>
    </message>
    <message>
        <source>ends after</source>
        <translation>endet nach</translation>
    </message>
    <message>
        <source>&amp;quiet</source>
        <translation>&amp;Ruhe</translation>
    </message>
    <message>
        <source>No attempt yet.</source>
        <translation>Noch kein Versuch.</translation>
    </message>
    <message>
        <source>Score against the threshold</source>
        <translation>Wert gegenüber der Schwelle</translation>
    </message>
    <message>
        <source>The attempt&apos;s score against the target&apos;s references, the threshold a match needs and the false-accept rate at that score</source>
        <translation>Der Wert des Versuchs gegenüber den Referenzen des Ziels, die Schwelle, die ein Treffer braucht, und die Falschakzeptanzrate bei diesem Wert</translation>
    </message>
    <message>
        <source>Nearest references</source>
        <translation>Nächste Referenzen</translation>
    </message>
    <message>
        <source>The library takes most similar to the attempt</source>
        <translation>Die dem Versuch ähnlichsten Aufnahmen der Bibliothek</translation>
    </message>
    <message>
        <source>Channel</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <source>Deviations</source>
        <translation>Abweichungen</translation>
    </message>
    <message>
        <source>Difference</source>
        <translation>Differenz</translation>
    </message>
    <message>
        <source>Usual spread</source>
        <translation>Übliche Streuung</translation>
    </message>
    <message>
        <source>Channels that differed most</source>
        <translation>Am stärksten abweichende Kanäle</translation>
    </message>
    <message>
        <source>How far each channel lay from the target&apos;s references, in their usual spread (1 = as far as a reference usually lies)</source>
        <translation>Wie weit jeder Kanal von den Referenzen des Ziels entfernt lag, in deren üblicher Streuung (1 = so weit, wie eine Referenz üblicherweise entfernt liegt)</translation>
    </message>
    <message>
        <source>Last attempt</source>
        <translation>Letzter Versuch</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Attempt</source>
        <translation>Versuch</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Urteil</translation>
    </message>
    <message>
        <source>Score</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Threshold</source>
        <translation>Schwelle</translation>
    </message>
    <message>
        <source>Most different</source>
        <translation>Größte Abweichung</translation>
    </message>
    <message>
        <source>Attempts of this session</source>
        <translation>Versuche dieser Sitzung</translation>
    </message>
    <message>
        <source>Session summary</source>
        <translation>Sitzungszusammenfassung</translation>
    </message>
    <message>
        <source>E&amp;xport CSV…</source>
        <translation>CSV e&amp;xportieren…</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>CSV exportieren</translation>
    </message>
    <message>
        <source>One row per attempt, as motiondex-cli practice writes it</source>
        <translation>Eine Zeile je Versuch, wie motiondex-cli practice sie schreibt</translation>
    </message>
    <message>
        <source>Save rep&amp;ort (PDF)…</source>
        <translation>Bericht s&amp;peichern (PDF)…</translation>
    </message>
    <message>
        <source>Save report</source>
        <translation>Bericht speichern</translation>
    </message>
    <message>
        <source>The printable session report: summary, plots, a table per sign and per attempt</source>
        <translation>Der druckbare Sitzungsbericht: Zusammenfassung, Diagramme, eine Tabelle je Gebärde und je Versuch</translation>
    </message>
    <message>
        <source>Kept in the library</source>
        <translation>In der Bibliothek aufbewahrt</translation>
    </message>
    <message>
        <source>Each session is saved in the library with its date and performer, after every attempt</source>
        <translation>Jede Sitzung wird nach jedem Versuch mit Datum und Person in der Bibliothek gespeichert</translation>
    </message>
    <message>
        <source>&amp;New session</source>
        <translation>Neue Sitzun&amp;g</translation>
    </message>
    <message>
        <source>New session</source>
        <translation>Neue Sitzung</translation>
    </message>
    <message>
        <source>Starts a new session; this one stays saved in the library (export it for a CSV or a report)</source>
        <translation>Startet eine neue Sitzung; diese bleibt in der Bibliothek gespeichert (exportieren Sie sie für eine CSV-Datei oder einen Bericht)</translation>
    </message>
    <message>
        <source>This session</source>
        <translation>Diese Sitzung</translation>
    </message>
    <message>
        <source>Export the session</source>
        <translation>Sitzung exportieren</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Save the session report</source>
        <translation>Sitzungsbericht speichern</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Written.</source>
        <translation>Geschrieben.</translation>
    </message>
    <message>
        <source>Saved in the library (session of %1).</source>
        <translation>In der Bibliothek gespeichert (Sitzung vom %1).</translation>
    </message>
    <message>
        <source>Not saved in the library: %1</source>
        <translation>Nicht in der Bibliothek gespeichert: %1</translation>
    </message>
    <message>
        <source>Targets: every sign of the library whose label begins with &quot;%1&quot;</source>
        <translation>Ziele: jede Gebärde der Bibliothek, deren Bezeichnung mit „%1“ beginnt</translation>
    </message>
    <message>
        <source>Targets: every sign of the library</source>
        <translation>Ziele: jede Gebärde der Bibliothek</translation>
    </message>
    <message numerus="yes">
        <source>Targets: the %n sign(s) of the lesson &quot;%1&quot;</source>
        <translation>
            <numerusform>Ziele: die %n Gebärde der Lektion „%1“</numerusform>
            <numerusform>Ziele: die %n Gebärden der Lektion „%1“</numerusform>
        </translation>
    </message>
    <message>
        <source>; without a take in the library: %1</source>
        <translation>; ohne Aufnahme in der Bibliothek: %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;attempt under way…&lt;/b&gt;</source>
        <translation>&lt;b&gt;Versuch läuft…&lt;/b&gt;</translation>
    </message>
    <message>
        <source>waiting for motion</source>
        <translation>wartet auf Bewegung</translation>
    </message>
    <message>
        <source>Grading…</source>
        <translation>Wird bewertet…</translation>
    </message>
    <message>
        <source>Saving in the library…</source>
        <translation>Wird in der Bibliothek gespeichert…</translation>
    </message>
    <message>
        <source>Correct: %1</source>
        <translation>Richtig: %1</translation>
    </message>
    <message>
        <source>Wrong sign: it looked like %1</source>
        <translation>Falsche Gebärde: sah aus wie %1</translation>
    </message>
    <message>
        <source>Not recognised as %1</source>
        <translation>Nicht als %1 erkannt</translation>
    </message>
    <message>
        <source>Not graded</source>
        <translation>Nicht bewertet</translation>
    </message>
    <message>
        <source>Score %1 against the threshold %2 of &quot;%3&quot; (%4); false-accept rate at this score %5%.</source>
        <translation>Wert %1 gegenüber der Schwelle %2 von „%3“ (%4); Falschakzeptanzrate bei diesem Wert %5 %.</translation>
    </message>
    <message>
        <source>%1 (Ψ %2)</source>
        <translation>%1 (Ψ %2)</translation>
    </message>
    <message>
        <source>Nearest references: %1</source>
        <translation>Nächste Referenzen: %1</translation>
    </message>
    <message>
        <source>%1: another export is still being written</source>
        <translation>%1: Ein anderer Export wird noch geschrieben</translation>
    </message>
    <message>
        <source>Practice session</source>
        <translation>Übungssitzung</translation>
    </message>
    <message>
        <source>%1 (Ψ %2, DTW %3)</source>
        <translation>%1 (Ψ %2, DTW %3)</translation>
    </message>
    <message>
        <source>close, not sure</source>
        <translation>nah, nicht sicher</translation>
    </message>
    <message>
        <source>Verdict of the attempt</source>
        <translation>Urteil über den Versuch</translation>
    </message>
    <message>
        <source>Correct, wrong sign (and the sign it looked like), close but not sure (the score reaches the target&apos;s &quot;uncertain&quot; threshold, not its match threshold) or not recognised</source>
        <translation>Richtig, falsche Gebärde (und die Gebärde, der er glich), nah, aber nicht sicher (der Wert erreicht die Schwelle des Ziels für „unsicher“, nicht seine Trefferschwelle) oder nicht erkannt</translation>
    </message>
    <message>
        <source>Every attempt graded since the session began; choose one to see its verdict and channels</source>
        <translation>Jeder seit Beginn der Sitzung bewertete Versuch; wählen Sie einen aus, um sein Urteil und seine Kanäle zu sehen</translation>
    </message>
    <message>
        <source>Attempts, correct, wrong sign, close but not sure, not recognised</source>
        <translation>Versuche, richtig, falsche Gebärde, nah, aber nicht sicher, nicht erkannt</translation>
    </message>
    <message>
        <source>Attempt %1</source>
        <translation>Versuch %1</translation>
    </message>
    <message>
        <source>Close to %1, but not sure</source>
        <translation>Nah an %1, aber nicht sicher</translation>
    </message>
    <message>
        <source>&quot;Uncertain&quot; begins at %1.</source>
        <translation>„Unsicher“ beginnt bei %1.</translation>
    </message>
    <message numerus="yes">
        <source>%n attempt(s): %1 correct, %2 wrong sign, %3 close but not sure, %4 not recognised, %5 not graded</source>
        <translation>
            <numerusform>%n Versuch: %1 richtig, %2 falsche Gebärde, %3 nah, aber nicht sicher, %4 nicht erkannt, %5 nicht bewertet</numerusform>
            <numerusform>%n Versuche: %1 richtig, %2 falsche Gebärde, %3 nah, aber nicht sicher, %4 nicht erkannt, %5 nicht bewertet</numerusform>
        </translation>
    </message>
    <message>
        <source>Who performs the attempts; printed on the session report, with their earlier sessions kept in the library</source>
        <translation>Wer die Versuche ausführt; erscheint im Sitzungsbericht, mit den früheren in der Bibliothek gespeicherten Sitzungen dieser Person</translation>
    </message>
    <message>
        <source>Earlier sessions</source>
        <translation>Frühere Sitzungen</translation>
    </message>
    <message>
        <source>The performer&apos;s earlier sessions kept in this library, the latest last; the session report lists them all beside this one</source>
        <translation>Die früheren in dieser Bibliothek gespeicherten Sitzungen der Person, die jüngste zuletzt; der Sitzungsbericht führt sie alle neben dieser auf</translation>
    </message>
    <message>
        <source>The earlier sessions of %1 could not be read: %2</source>
        <translation>Die früheren Sitzungen von %1 konnten nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>No earlier session of %1 in this library.</source>
        <translation>Keine frühere Sitzung von %1 in dieser Bibliothek.</translation>
    </message>
    <message>
        <source>%1: %2 of %3 correct</source>
        <translation>%1: %2 von %3 richtig</translation>
    </message>
    <message numerus="yes">
        <source>%n earlier session(s) of %1 in this library: %2</source>
        <translation>
            <numerusform>%n frühere Sitzung von %1 in dieser Bibliothek: %2</numerusform>
            <numerusform>%n frühere Sitzungen von %1 in dieser Bibliothek: %2</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 (still)</source>
        <translation>%1 (ruhig)</translation>
    </message>
    <message>
        <source>The references hold this channel (nearly) still, so its deviations are counted against a tenth of the median channel&apos;s spread instead</source>
        <translation>Die Referenzen halten diesen Kanal (fast) ruhig, daher werden seine Abweichungen stattdessen an einem Zehntel der Streuung des mittleren Kanals gemessen</translation>
    </message>
</context>
<context>
    <name>motiondex::RecordPanel</name>
    <message>
        <source>Source</source>
        <translation>Quelle</translation>
    </message>
    <message>
        <source>Where live frames come from: a demo replay, a take file, or a connected HID glove; F5 starts and stops it</source>
        <translation>Woher die Live-Frames kommen: eine Demo-Wiedergabe, eine Aufnahmedatei oder ein angeschlossener HID-Handschuh; F5 startet und stoppt sie</translation>
    </message>
    <message>
        <source>&lt;p&gt;The &lt;b&gt;source&lt;/b&gt; of live frames. A &lt;i&gt;demo replay&lt;/i&gt; plays a synthetic glove gesture in a loop, as if a glove were moving; &lt;i&gt;Replay a take file…&lt;/i&gt; asks for a file; a connected HID glove appears here by itself when plugged in.&lt;/p&gt;&lt;p&gt;Start source (F5) starts it; each new window of frames is matched against the library.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Die &lt;b&gt;Quelle&lt;/b&gt; der Live-Frames. Eine &lt;i&gt;Demo-Wiedergabe&lt;/i&gt; spielt eine synthetische Handschuhgeste in einer Schleife ab, als bewegte sich ein Handschuh; &lt;i&gt;Aufnahmedatei wiedergeben…&lt;/i&gt; fragt nach einer Datei; ein angeschlossener HID-Handschuh erscheint hier von selbst, sobald er eingesteckt wird.&lt;/p&gt;&lt;p&gt;Quelle starten (F5) startet sie; jedes neue Fenster von Frames wird mit der Bibliothek abgeglichen.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Source stopped.</source>
        <translation>Quelle gestoppt.</translation>
    </message>
    <message>
        <source>Source:</source>
        <translation>Quelle:</translation>
    </message>
    <message>
        <source>Live channels</source>
        <translation>Live-Kanäle</translation>
    </message>
    <message>
        <source>live source</source>
        <translation>Live-Quelle</translation>
    </message>
    <message>
        <source>&lt;p&gt;The newest seconds of the live source, one line per channel. Untick a channel in the list to hide it.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Die neuesten Sekunden der Live-Quelle, eine Linie je Kanal. Entfernen Sie das Häkchen eines Kanals in der Liste, um ihn auszublenden.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Live: %1</source>
        <translation>Live: %1</translation>
    </message>
    <message>
        <source>Window shorter than %1 frames (%2 so far): no ranking yet.</source>
        <translation>Fenster kürzer als %1 Frames (bisher %2): noch keine Rangfolge.</translation>
    </message>
    <message>
        <source> frames</source>
        <translation> Frames</translation>
    </message>
    <message>
        <source>Live matching window</source>
        <translation>Fenster für den Live-Abgleich</translation>
    </message>
    <message>
        <source>How many of the newest frames each live query uses; by default the library&apos;s typical take length.</source>
        <translation>Wie viele der neuesten Frames jede Live-Abfrage verwendet; standardmäßig die typische Aufnahmelänge der Bibliothek.</translation>
    </message>
    <message>
        <source>Matches shown</source>
        <translation>Angezeigte Treffer</translation>
    </message>
    <message>
        <source>How many of the best matches the list shows (top k)</source>
        <translation>Wie viele der besten Treffer die Liste zeigt (Top k)</translation>
    </message>
    <message>
        <source>Search mode</source>
        <translation>Suchmodus</translation>
    </message>
    <message>
        <source>How the library is searched: Exact gives the full scan&apos;s answer faster, Tree follows the paper&apos;s single path (fastest, may miss), Full scan scores every take</source>
        <translation>Wie die Bibliothek durchsucht wird: Exakt liefert die Antwort der vollständigen Suche schneller, Baum folgt dem einzelnen Pfad des Artikels (am schnellsten, kann etwas übersehen), Vollständige Suche bewertet jede Aufnahme</translation>
    </message>
    <message>
        <source>Exact (the full scan&apos;s answer)</source>
        <translation>Exakt (wie vollständige Suche)</translation>
    </message>
    <message>
        <source>Tree (the paper&apos;s one-path search)</source>
        <translation>Baum (Ein-Pfad-Suche des Artikels)</translation>
    </message>
    <message>
        <source>Full scan</source>
        <translation>Vollständige Suche</translation>
    </message>
    <message>
        <source>Expected sign</source>
        <translation>Erwartete Gebärde</translation>
    </message>
    <message>
        <source>Ask &quot;was this an attempt at this label?&quot;: the verdict then compares with that label&apos;s references.</source>
        <translation>Fragen: „War das ein Versuch dieser Bezeichnung?“ Das Urteil vergleicht dann mit den Referenzen dieser Bezeichnung.</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Expected&lt;/b&gt;: with &lt;i&gt;any label&lt;/i&gt; the verdict says which label the motion is most like. Choose a label (the sign a student was asked to perform) and the verdict answers &quot;was this that sign?&quot;: &lt;i&gt;Yes, this was …&lt;/i&gt;, &lt;i&gt;Uncertain&lt;/i&gt; or &lt;i&gt;Not …&lt;/i&gt;.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Erwartet&lt;/b&gt;: Mit &lt;i&gt;beliebige Bezeichnung&lt;/i&gt; sagt das Urteil, welcher Bezeichnung die Bewegung am ähnlichsten ist. Wählen Sie eine Bezeichnung (die Gebärde, die eine lernende Person ausführen sollte), dann beantwortet das Urteil die Frage „War das diese Gebärde?“: &lt;i&gt;Ja, das war …&lt;/i&gt;, &lt;i&gt;Unsicher&lt;/i&gt; oder &lt;i&gt;Nicht …&lt;/i&gt;.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>any label</source>
        <translation>beliebige Bezeichnung</translation>
    </message>
    <message>
        <source>Best matches</source>
        <translation>Beste Treffer</translation>
    </message>
    <message>
        <source>The library&apos;s takes most like the motion, best first. Ψ (0 to 1) compares the directions in which two takes move (their singular vectors), weighted by how much of the motion each direction carries: 1 is the same motion, lower is less alike.</source>
        <translation>Die der Bewegung ähnlichsten Aufnahmen der Bibliothek, die beste zuerst. Ψ (0 bis 1) vergleicht die Richtungen, in denen sich zwei Aufnahmen bewegen (ihre Singulärvektoren), gewichtet danach, wie viel der Bewegung jede Richtung trägt: 1 ist dieselbe Bewegung, niedriger ist weniger ähnlich.</translation>
    </message>
    <message>
        <source>No query yet.</source>
        <translation>Noch keine Abfrage.</translation>
    </message>
    <message>
        <source>Match, uncertain or no match: the score compares the best label&apos;s Ψ with the best other label&apos;s; &quot;match needs&quot; is the threshold calibrated on this library</source>
        <translation>Treffer, unsicher oder kein Treffer: Der Wert vergleicht das Ψ der besten Bezeichnung mit dem der besten anderen; „Treffer ab“ ist die auf dieser Bibliothek kalibrierte Schwelle</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Urteil</translation>
    </message>
    <message>
        <source>Start a source or choose Match on a take.</source>
        <translation>Starten Sie eine Quelle oder wählen Sie „Abgleichen“ für eine Aufnahme.</translation>
    </message>
    <message>
        <source>Live matching</source>
        <translation>Live-Abgleich</translation>
    </message>
    <message>
        <source>Window</source>
        <translation>Fenster</translation>
    </message>
    <message>
        <source>Top k</source>
        <translation>Top k</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Suche</translation>
    </message>
    <message>
        <source>Expected</source>
        <translation>Erwartet</translation>
    </message>
    <message>
        <source>Recorded take: drag the dashed lines to trim it</source>
        <translation>Aufzeichnung: Ziehen Sie die gestrichelten Linien, um sie zuzuschneiden</translation>
    </message>
    <message>
        <source>recorded take</source>
        <translation>Aufzeichnung</translation>
    </message>
    <message>
        <source>&lt;p&gt;The last recording, whole. Drag the two dashed lines (or set the &lt;i&gt;Trim from&lt;/i&gt; and &lt;i&gt;to&lt;/i&gt; frames) to cut off what is not the motion before you enroll it.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Die letzte Aufzeichnung, vollständig. Ziehen Sie die beiden gestrichelten Linien (oder setzen Sie die Frames &lt;i&gt;Zuschneiden von&lt;/i&gt; und &lt;i&gt;bis&lt;/i&gt;), um abzuschneiden, was vor und nach der Bewegung nicht dazugehört, bevor Sie sie einlernen.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Trim from frame</source>
        <translation>Zuschneiden ab Frame</translation>
    </message>
    <message>
        <source>The first frame of the recording that is kept; the left dashed line in the plot</source>
        <translation>Der erste Frame der Aufzeichnung, der erhalten bleibt; die linke gestrichelte Linie im Diagramm</translation>
    </message>
    <message>
        <source>Trim to frame</source>
        <translation>Zuschneiden bis Frame</translation>
    </message>
    <message>
        <source>The last frame of the recording that is kept; the right dashed line in the plot</source>
        <translation>Der letzte Frame der Aufzeichnung, der erhalten bleibt; die rechte gestrichelte Linie im Diagramm</translation>
    </message>
    <message>
        <source>label, e.g. wave</source>
        <translation>Bezeichnung, z. B. wave</translation>
    </message>
    <message>
        <source>Label of the recording</source>
        <translation>Bezeichnung der Aufzeichnung</translation>
    </message>
    <message>
        <source>The label the recording is enrolled under, e.g. the sign it shows; the library&apos;s labels are offered as you type</source>
        <translation>Die Bezeichnung, unter der die Aufzeichnung eingelernt wird, z. B. die Gebärde, die sie zeigt; die Bezeichnungen der Bibliothek werden beim Tippen angeboten</translation>
    </message>
    <message>
        <source>performer</source>
        <translation>Person</translation>
    </message>
    <message>
        <source>Performer of the recording</source>
        <translation>Person der Aufzeichnung</translation>
    </message>
    <message>
        <source>Who performed it (optional): a student&apos;s or patient&apos;s name or code</source>
        <translation>Wer sie ausgeführt hat (optional): Name oder Kennung einer lernenden Person oder eines Patienten</translation>
    </message>
    <message>
        <source>Enroll</source>
        <translation>Einlernen</translation>
    </message>
    <message>
        <source>Store the trimmed recording in the library under its label</source>
        <translation>Die zugeschnittene Aufzeichnung unter ihrer Bezeichnung in der Bibliothek speichern</translation>
    </message>
    <message>
        <source>Store the trimmed recording in the library under its label (Edit ▸ Undo takes it back)</source>
        <translation>Die zugeschnittene Aufzeichnung unter ihrer Bezeichnung in der Bibliothek speichern (Bearbeiten ▸ Rückgängig nimmt das zurück)</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Enroll&lt;/b&gt; stores the trimmed recording in the library as a reference take of its label; the index is rebuilt in the background and the take is found by the next queries.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Einlernen&lt;/b&gt; speichert die zugeschnittene Aufzeichnung als Referenzaufnahme ihrer Bezeichnung in der Bibliothek; der Index wird im Hintergrund neu aufgebaut, und die nächsten Abfragen finden die Aufnahme.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Match</source>
        <translation>Abgleichen</translation>
    </message>
    <message>
        <source>Match the recording</source>
        <translation>Aufzeichnung abgleichen</translation>
    </message>
    <message>
        <source>Match the trimmed recording against the library; the verdict and the list on the right show the answer</source>
        <translation>Die zugeschnittene Aufzeichnung mit der Bibliothek abgleichen; das Urteil und die Liste rechts zeigen die Antwort</translation>
    </message>
    <message>
        <source>the recording</source>
        <translation>Aufzeichnung</translation>
    </message>
    <message>
        <source>Record a take to review it here.</source>
        <translation>Zeichnen Sie eine Aufnahme auf, um sie hier zu prüfen.</translation>
    </message>
    <message>
        <source>Trim from</source>
        <translation>Zuschneiden von</translation>
    </message>
    <message>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <source>Matching %1…</source>
        <translation>%1 wird abgeglichen…</translation>
    </message>
    <message>
        <source>&lt;b&gt;No ranking&lt;/b&gt;</source>
        <translation>&lt;b&gt;Keine Rangfolge&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Updated %1 · %2 of %3 takes Ψ-scored (%4 search) · query %5</source>
        <translation>Aktualisiert %1 · %2 von %3 Aufnahmen mit Ψ bewertet (Suche: %4) · Abfrage %5</translation>
    </message>
    <message>
        <source>Recorded %1 frames (%2 s). Trim, label and enroll it.</source>
        <translation>%1 Frames aufgezeichnet (%2 s). Schneiden Sie die Aufzeichnung zu, bezeichnen Sie sie und lernen Sie sie ein.</translation>
    </message>
    <message>
        <source>Give the take a label before enrolling it.</source>
        <translation>Geben Sie der Aufnahme vor dem Einlernen eine Bezeichnung.</translation>
    </message>
    <message>
        <source>Enrolled &quot;%1&quot; (%2 frames).</source>
        <translation>„%1“ eingelernt (%2 Frames).</translation>
    </message>
    <message>
        <source>the live window</source>
        <translation>Live-Fenster</translation>
    </message>
    <message>
        <source>View with the query in 3-D</source>
        <translation>Mit der Abfrage in 3D ansehen</translation>
    </message>
    <message>
        <source>View the match with the query</source>
        <translation>Treffer mit der Abfrage ansehen</translation>
    </message>
    <message>
        <source>Plays the chosen match (the best one when none is chosen) beside the query, in step; double-clicking a match does the same</source>
        <translation>Spielt den gewählten Treffer (den besten, wenn keiner gewählt ist) neben der Abfrage im Gleichschritt ab; ein Doppelklick auf einen Treffer tut dasselbe</translation>
    </message>
    <message>
        <source>query (%1)</source>
        <translation>Abfrage (%1)</translation>
    </message>
    <message>
        <source> · DTW put &quot;%1&quot; before Ψ&apos;s &quot;%2&quot;</source>
        <translation> · DTW stellte „%1“ vor „%2“ von Ψ</translation>
    </message>
    <message>
        <source>&lt;font color=&apos;#b91c1c&apos;&gt;&lt;b&gt;No match&lt;/b&gt;&lt;/font&gt;&lt;br&gt;%1</source>
        <translation>&lt;font color=&apos;#b91c1c&apos;&gt;&lt;b&gt;Kein Treffer&lt;/b&gt;&lt;/font&gt;&lt;br&gt;%1</translation>
    </message>
    <message>
        <source>Updated %1 · not ranked</source>
        <translation>Aktualisiert %1 · nicht eingeordnet</translation>
    </message>
</context>
<context>
    <name>motiondex::ServerLibraryDialog</name>
    <message>
        <source>Open server library</source>
        <translation>Server-Bibliothek öffnen</translation>
    </message>
    <message>
        <source>Server</source>
        <translation>Server</translation>
    </message>
    <message>
        <source>The host name or address of the PostgreSQL server that keeps the shared library</source>
        <translation>Der Hostname oder die Adresse des PostgreSQL-Servers, auf dem die geteilte Bibliothek liegt</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Port</translation>
    </message>
    <message>
        <source>The server&apos;s port (PostgreSQL&apos;s default is 5432)</source>
        <translation>Der Port des Servers (Standard bei PostgreSQL ist 5432)</translation>
    </message>
    <message>
        <source>for example motiondex</source>
        <translation>zum Beispiel motiondex</translation>
    </message>
    <message>
        <source>Database</source>
        <translation>Datenbank</translation>
    </message>
    <message>
        <source>The database that holds the library. An empty database becomes a new library.</source>
        <translation>Die Datenbank, die die Bibliothek enthält. Eine leere Datenbank wird zu einer neuen Bibliothek.</translation>
    </message>
    <message>
        <source>User</source>
        <translation>Benutzer</translation>
    </message>
    <message>
        <source>The database role to log in as. What it may do decides what you can do: a role that may only read opens the library for searching and practice.</source>
        <translation>Die Datenbankrolle für die Anmeldung. Was sie darf, bestimmt, was Sie tun können: Mit einer Rolle, die nur lesen darf, öffnet sich die Bibliothek zum Suchen und Üben.</translation>
    </message>
    <message>
        <source>As libpq negotiates (prefer TLS)</source>
        <translation>Wie libpq aushandelt (TLS bevorzugt)</translation>
    </message>
    <message>
        <source>Require TLS</source>
        <translation>TLS erforderlich</translation>
    </message>
    <message>
        <source>Require TLS and verify the server&apos;s certificate</source>
        <translation>TLS erforderlich und Zertifikat des Servers prüfen</translation>
    </message>
    <message>
        <source>No TLS</source>
        <translation>Kein TLS</translation>
    </message>
    <message>
        <source>Encryption</source>
        <translation>Verschlüsselung</translation>
    </message>
    <message>
        <source>Whether the connection must be encrypted (libpq&apos;s sslmode). Verifying the certificate needs the server&apos;s root certificate in ~/.postgresql/root.crt.</source>
        <translation>Ob die Verbindung verschlüsselt sein muss (sslmode von libpq). Zum Prüfen des Zertifikats wird das Stammzertifikat des Servers in ~/.postgresql/root.crt benötigt.</translation>
    </message>
    <message>
        <source>Address</source>
        <translation>Adresse</translation>
    </message>
    <message>
        <source>The library&apos;s address, as motiondex-cli takes it and the recent list keeps it</source>
        <translation>Die Adresse der Bibliothek, wie motiondex-cli sie annimmt und die Liste der zuletzt geöffneten sie speichert</translation>
    </message>
    <message>
        <source>The password, when the server asks for one, comes from ~/.pgpass or the PGPASSWORD variable; MotionDex does not ask for it or keep it.</source>
        <translation>Das Passwort kommt, wenn der Server eines verlangt, aus ~/.pgpass oder der Variablen PGPASSWORD; MotionDex fragt nicht danach und speichert es nicht.</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Öffnen</translation>
    </message>
    <message>
        <source>Open the library on the server</source>
        <translation>Die Bibliothek auf dem Server öffnen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Close without opening a library</source>
        <translation>Schließen, ohne eine Bibliothek zu öffnen</translation>
    </message>
    <message>
        <source>&amp;Server:</source>
        <translation>&amp;Server:</translation>
    </message>
    <message>
        <source>&amp;Port:</source>
        <translation>&amp;Port:</translation>
    </message>
    <message>
        <source>&amp;Database:</source>
        <translation>&amp;Datenbank:</translation>
    </message>
    <message>
        <source>&amp;User:</source>
        <translation>&amp;Benutzer:</translation>
    </message>
    <message>
        <source>&amp;Encryption:</source>
        <translation>&amp;Verschlüsselung:</translation>
    </message>
    <message>
        <source>Address:</source>
        <translation>Adresse:</translation>
    </message>
    <message>
        <source>(name a database)</source>
        <translation>(Datenbank angeben)</translation>
    </message>
</context>
<context>
    <name>motiondex::SettingNames</name>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>channels</source>
        <translation>Kanäle</translation>
    </message>
    <message>
        <source>centred</source>
        <translation>zentriert</translation>
    </message>
    <message>
        <source>tree</source>
        <translation>Baum</translation>
    </message>
    <message>
        <source>scan</source>
        <translation>vollständig</translation>
    </message>
    <message>
        <source>exact</source>
        <translation>exakt</translation>
    </message>
    <message>
        <source>match</source>
        <translation>Treffer</translation>
    </message>
    <message>
        <source>uncertain</source>
        <translation>unsicher</translation>
    </message>
    <message>
        <source>no match</source>
        <translation>kein Treffer</translation>
    </message>
    <message>
        <source>the lesser of Ψ&apos;s ratio %1 and DTW&apos;s %2</source>
        <translation>das kleinere von Ψs Verhältnis %1 und dem von DTW %2</translation>
    </message>
    <message>
        <source>centred, scaled per take</source>
        <translation>zentriert, je Aufnahme skaliert</translation>
    </message>
</context>
<context>
    <name>motiondex::TakeTableModel</name>
    <message>
        <source>Not searchable: %1</source>
        <translation>Nicht durchsuchbar: %1</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>no: %1</source>
        <translation>nein: %1</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>Bezeichnung</translation>
    </message>
    <message>
        <source>Performer</source>
        <translation>Person</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Quelle</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Frames</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>Channels</source>
        <translation>Kanäle</translation>
    </message>
    <message>
        <source>Indexed</source>
        <translation>Indiziert</translation>
    </message>
    <message>
        <source>Lessons</source>
        <translation>Lektionen</translation>
    </message>
</context>
<context>
    <name>motiondex::TraceModel</name>
    <message>
        <source>Level</source>
        <translation>Ebene</translation>
    </message>
    <message>
        <source>Query value</source>
        <translation>Abfragewert</translation>
    </message>
    <message>
        <source>Entry</source>
        <translation>Eintrag</translation>
    </message>
    <message>
        <source>Entry interval</source>
        <translation>Eintragsintervall</translation>
    </message>
    <message>
        <source>Entries in node</source>
        <translation>Einträge im Knoten</translation>
    </message>
    <message>
        <source>Occupied</source>
        <translation>Belegt</translation>
    </message>
    <message>
        <source>Candidates left</source>
        <translation>Verbleibende Kandidaten</translation>
    </message>
</context>
<context>
    <name>motiondex::TracePanel</name>
    <message>
        <source>Candidates remaining per level</source>
        <translation>Verbleibende Kandidaten je Ebene</translation>
    </message>
    <message>
        <source>Tree path of the last query</source>
        <translation>Baumpfad der letzten Abfrage</translation>
    </message>
    <message>
        <source>One row per tree level: the query&apos;s feature value there, the entry it fell in, and how many candidates were left; the level where the selected take was pruned is highlighted</source>
        <translation>Eine Zeile je Baumebene: der Merkmalswert der Abfrage dort, der Eintrag, in den er fiel, und wie viele Kandidaten übrig blieben; die Ebene, auf der die ausgewählte Aufnahme verworfen wurde, ist hervorgehoben</translation>
    </message>
    <message>
        <source>Candidates per level</source>
        <translation>Kandidaten je Ebene</translation>
    </message>
    <message>
        <source>How many library takes were still reachable at each level of the index tree for the last query</source>
        <translation>Wie viele Aufnahmen der Bibliothek bei der letzten Abfrage auf jeder Ebene des Indexbaums noch erreichbar waren</translation>
    </message>
    <message>
        <source>No query yet: start a source or choose Match on a take.</source>
        <translation>Noch keine Abfrage: Starten Sie eine Quelle oder wählen Sie „Abgleichen“ für eine Aufnahme.</translation>
    </message>
    <message>
        <source>Select a take in the library to see where this query pruned it.</source>
        <translation>Wählen Sie eine Aufnahme in der Bibliothek aus, um zu sehen, wo diese Abfrage sie verworfen hat.</translation>
    </message>
    <message>
        <source>Query at %1 (%2 search, ε = %3).</source>
        <translation>Abfrage um %1 (Suche: %2, ε = %3).</translation>
    </message>
    <message>
        <source>It stopped when the highest bound left (%1) fell below the k-th best Ψ (%2): no unscored take could enter the top-k; %3 were never scored.</source>
        <translation>Sie endete, als die höchste verbleibende Schranke (%1) unter das k-beste Ψ (%2) fiel: Keine unbewertete Aufnahme konnte mehr in die Top k gelangen; %3 wurden nie bewertet.</translation>
    </message>
    <message>
        <source>It looked at every take.</source>
        <translation>Sie hat jede Aufnahme betrachtet.</translation>
    </message>
    <message>
        <source>Tree search: %1 of %2 takes survived the path below and were Ψ-scored.</source>
        <translation>Baumsuche: %1 von %2 Aufnahmen überstanden den Pfad unten und wurden mit Ψ bewertet.</translation>
    </message>
    <message>
        <source>Full scan: all %1 takes Ψ-scored.</source>
        <translation>Vollständige Suche: alle %1 Aufnahmen mit Ψ bewertet.</translation>
    </message>
    <message>
        <source>candidates</source>
        <translation>Kandidaten</translation>
    </message>
    <message>
        <source>level</source>
        <translation>Ebene</translation>
    </message>
    <message>
        <source>takes reachable</source>
        <translation>erreichbare Aufnahmen</translation>
    </message>
    <message>
        <source>Take %1 (&quot;%2&quot;) is not in the index this query used.</source>
        <translation>Aufnahme %1 („%2“) ist nicht in dem Index, den diese Abfrage verwendet hat.</translation>
    </message>
    <message>
        <source>&lt;br&gt;Exact search: feature distance %1, so Ψ ≤ %2; its Ψ is %3.</source>
        <translation>&lt;br&gt;Exakte Suche: Merkmalsabstand %1, also Ψ ≤ %2; ihr Ψ ist %3.</translation>
    </message>
    <message>
        <source>Take %1 (&quot;%2&quot;) &lt;b&gt;survived&lt;/b&gt; every level of the tree: it is a candidate of this query.</source>
        <translation>Aufnahme %1 („%2“) hat jede Ebene des Baums &lt;b&gt;überstanden&lt;/b&gt;: Sie ist ein Kandidat dieser Abfrage.</translation>
    </message>
    <message>
        <source>Take %1 (&quot;%2&quot;) was &lt;b&gt;pruned at level %3&lt;/b&gt;: its component %4 was inserted into entries %5–%6 (range [%7, %8]), but the query&apos;s value %9 took entry %10 [%11, %12].</source>
        <translation>Aufnahme %1 („%2“) wurde &lt;b&gt;auf Ebene %3 verworfen&lt;/b&gt;: Ihre Komponente %4 wurde in die Einträge %5–%6 eingefügt (Bereich [%7, %8]), aber der Wert %9 der Abfrage fiel in Eintrag %10 [%11, %12].</translation>
    </message>
    <message>
        <source>Exact search: a first bound of each of the %1 takes, refined with the other singular vectors for %2 of them, then Ψ bin by bin from the highest bounds: %3 takes Ψ-scored (%4%). %5</source>
        <translation>Exakte Suche: eine erste Schranke für jede der %1 Aufnahmen, für %2 davon mit den übrigen Singulärvektoren verfeinert, dann Ψ Klasse für Klasse ab den höchsten Schranken: %3 Aufnahmen mit Ψ bewertet (%4 %). %5</translation>
    </message>
    <message>
        <source>Second opinion: DTW compared the %1 best matches frame by frame and agrees with Ψ on &quot;%2&quot;.</source>
        <translation>Zweite Meinung: DTW verglich die %1 besten Treffer Bild für Bild und stimmt mit Ψ in „%2“ überein.</translation>
    </message>
    <message>
        <source>Second opinion: DTW compared the %1 best matches frame by frame and puts &quot;%2&quot; first, where Ψ put &quot;%3&quot;; the verdict judges &quot;%2&quot;.</source>
        <translation>Zweite Meinung: DTW verglich die %1 besten Treffer Bild für Bild und stellt „%2“ an die erste Stelle, wo Ψ „%3“ hatte; das Urteil bewertet „%2“.</translation>
    </message>
</context>
<context>
    <name>motiondex::TuningPanel</name>
    <message>
        <source>Index parameters of this library</source>
        <translation>Indexparameter dieser Bibliothek</translation>
    </message>
    <message>
        <source>Centred on each take, library scale (default for gloves and sensors)</source>
        <translation>Je Aufnahme zentriert, Skala der Bibliothek (Standard für Handschuhe und Sensoren)</translation>
    </message>
    <message>
        <source>Channels standardised over the library</source>
        <translation>Kanäle über die Bibliothek standardisiert</translation>
    </message>
    <message>
        <source>None: raw values (the paper; default for body capture)</source>
        <translation>Keine: Rohwerte (wie im Artikel; Standard für Motion Capture des Körpers)</translation>
    </message>
    <message>
        <source>Input normalisation</source>
        <translation>Eingangsnormalisierung</translation>
    </message>
    <message>
        <source>How takes are prepared before their SVD; the same for the library and every query. A new library takes the default of its first import: none for BVH, ASF/AMC and C3D, centred otherwise.</source>
        <translation>Wie Aufnahmen vor ihrer SVD vorbereitet werden; gleich für die Bibliothek und jede Abfrage. Eine neue Bibliothek übernimmt den Standard ihres ersten Imports: keine für BVH, ASF/AMC und C3D, sonst zentriert.</translation>
    </message>
    <message>
        <source>Input</source>
        <translation>Eingabe</translation>
    </message>
    <message>
        <source>Exact (the full scan&apos;s answer)</source>
        <translation>Exakt (wie vollständige Suche)</translation>
    </message>
    <message>
        <source>Tree (the paper&apos;s one path)</source>
        <translation>Baum (ein Pfad, wie im Artikel)</translation>
    </message>
    <message>
        <source>Full scan</source>
        <translation>Vollständige Suche</translation>
    </message>
    <message>
        <source>Default search mode</source>
        <translation>Standard-Suchmodus</translation>
    </message>
    <message>
        <source>How the library&apos;s queries search: Exact returns the full scan&apos;s top-k using a proven bound of Ψ; Tree follows the paper&apos;s single path (fastest, may miss takes); Full scan scores every take</source>
        <translation>Wie die Abfragen der Bibliothek suchen: Exakt liefert die Top k der vollständigen Suche mithilfe einer bewiesenen Schranke für Ψ; Baum folgt dem einzelnen Pfad des Artikels (am schnellsten, kann Aufnahmen übersehen); Vollständige Suche bewertet jede Aufnahme</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Suche</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>Verdict false-accept rate</source>
        <translation>Falschakzeptanzrate</translation>
    </message>
    <message>
        <source>A &quot;match&quot; needs a score that at most this share of the library&apos;s wrong answers reach (calibrated leaving each take and its session out).</source>
        <translation>Ein „Treffer“ braucht einen Wert, den höchstens dieser Anteil der falschen Antworten der Bibliothek erreicht (kalibriert unter Auslassung jeder Aufnahme mit ihrer Sitzung).</translation>
    </message>
    <message>
        <source>&lt;p&gt;Lower: fewer wrong labels called a match, more right ones only &quot;uncertain&quot;. Higher: the reverse.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Niedriger: Weniger falsche Bezeichnungen gelten als Treffer, mehr richtige nur als „unsicher“. Höher: umgekehrt.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>ε scales the interval each take is inserted into at every level (its value ± εδ): larger keeps more candidates (higher recall, less pruning), smaller prunes more</source>
        <translation>ε skaliert das Intervall, in das jede Aufnahme auf jeder Ebene eingefügt wird (ihr Wert ± εδ): größer behält mehr Kandidaten (höherer Recall, weniger verworfen), kleiner verwirft mehr</translation>
    </message>
    <message>
        <source>ε, entry interval factor (slider)</source>
        <translation>ε, Intervallfaktor (Schieberegler)</translation>
    </message>
    <message>
        <source>ε, entry interval factor</source>
        <translation>ε, Intervallfaktor</translation>
    </message>
    <message>
        <source>ε (entry interval factor)</source>
        <translation>ε (Intervallfaktor)</translation>
    </message>
    <message>
        <source>Tree levels</source>
        <translation>Baumebenen</translation>
    </message>
    <message>
        <source>How many feature components the interval tree uses, one level each; more levels prune more but a take that strays at any level is lost to the tree search</source>
        <translation>Wie viele Merkmalskomponenten der Intervallbaum verwendet, je eine Ebene; mehr Ebenen verwerfen mehr, aber eine Aufnahme, die auf irgendeiner Ebene abweicht, geht der Baumsuche verloren</translation>
    </message>
    <message>
        <source>Max entries per node</source>
        <translation>Max. Einträge je Knoten</translation>
    </message>
    <message>
        <source>The most intervals one tree node is cut into; caps the memory of a small δ</source>
        <translation>Die größte Zahl von Intervallen, in die ein Baumknoten geteilt wird; begrenzt den Speicherbedarf eines kleinen δ</translation>
    </message>
    <message>
        <source>k for Psi</source>
        <translation>k für Psi</translation>
    </message>
    <message>
        <source>How many singular vectors of each take Ψ compares; the first ones carry most of the motion</source>
        <translation>Wie viele Singulärvektoren jeder Aufnahme Ψ vergleicht; die ersten tragen den größten Teil der Bewegung</translation>
    </message>
    <message>
        <source>Largest spread (paper)</source>
        <translation>Größte Streuung (Artikel)</translation>
    </message>
    <message>
        <source>Quantile of label spreads</source>
        <translation>Quantil der Bezeichnungsstreuungen</translation>
    </message>
    <message>
        <source>δ estimator</source>
        <translation>δ-Schätzer</translation>
    </message>
    <message>
        <source>δ of a level is how far takes of one label spread there. Largest spread (the paper) takes the widest label; a quantile of the labels&apos; spreads ignores a few outliers</source>
        <translation>δ einer Ebene gibt an, wie weit die Aufnahmen einer Bezeichnung dort streuen. Größte Streuung (wie im Artikel) nimmt die am weitesten streuende Bezeichnung; ein Quantil der Streuungen der Bezeichnungen ignoriert einige Ausreißer</translation>
    </message>
    <message>
        <source>δ quantile</source>
        <translation>δ-Quantil</translation>
    </message>
    <message>
        <source>Which quantile of the labels&apos; spreads is δ (with the quantile estimator): 1 is the largest</source>
        <translation>Welches Quantil der Streuungen der Bezeichnungen δ ist (mit dem Quantil-Schätzer): 1 ist das größte</translation>
    </message>
    <message>
        <source>q</source>
        <translation>q</translation>
    </message>
    <message>
        <source>Level</source>
        <translation>Ebene</translation>
    </message>
    <message>
        <source>Estimated δ</source>
        <translation>Geschätztes δ</translation>
    </message>
    <message>
        <source>Override δ</source>
        <translation>Eigenes δ</translation>
    </message>
    <message>
        <source>Per-level δ</source>
        <translation>δ je Ebene</translation>
    </message>
    <message>
        <source>Type a value in Override δ to replace the estimate for that level; clear it to use the estimate.</source>
        <translation>Geben Sie unter „Eigenes δ“ einen Wert ein, um die Schätzung für diese Ebene zu ersetzen; leeren Sie das Feld, um die Schätzung zu verwenden.</translation>
    </message>
    <message>
        <source>Apply and rebuild</source>
        <translation>Anwenden und neu aufbauen</translation>
    </message>
    <message>
        <source>Store these parameters in the library and rebuild its index</source>
        <translation>Diese Parameter in der Bibliothek speichern und ihren Index neu aufbauen</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>Zurücksetzen</translation>
    </message>
    <message>
        <source>Undo the edits above: show the parameters the library applies</source>
        <translation>Die Änderungen oben verwerfen: die Parameter zeigen, die die Bibliothek anwendet</translation>
    </message>
    <message>
        <source>Run sweep…</source>
        <translation>Durchlauf…</translation>
    </message>
    <message>
        <source>Run sweep</source>
        <translation>Parameterdurchlauf starten</translation>
    </message>
    <message>
        <source>Rebuild the index for a range of ε and of levels and chart pruning and recall (the library itself is not changed)</source>
        <translation>Den Index für einen Bereich von ε und von Ebenen neu aufbauen und Verwerfungsrate und Recall darstellen (die Bibliothek selbst wird nicht geändert)</translation>
    </message>
    <message>
        <source> % recall</source>
        <translation> % Recall</translation>
    </message>
    <message>
        <source>Target recall</source>
        <translation>Ziel-Recall</translation>
    </message>
    <message>
        <source>The share of the true best matches the tree search must keep when δ and ε are chosen</source>
        <translation>Der Anteil der tatsächlich besten Treffer, den die Baumsuche bei der Wahl von δ und ε behalten muss</translation>
    </message>
    <message>
        <source>Choose δ and ε</source>
        <translation>δ und ε wählen</translation>
    </message>
    <message>
        <source>Try δ estimators and ε on the library itself (each take left out with its session) and fill in the setting that prunes most while keeping this recall; Apply to use it</source>
        <translation>δ-Schätzer und ε auf der Bibliothek selbst erproben (jede Aufnahme mit ihrer Sitzung ausgelassen) und die Einstellung eintragen, die bei diesem Recall am meisten verwirft; zum Verwenden anwenden</translation>
    </message>
    <message>
        <source>Tune for</source>
        <translation>Abstimmen auf</translation>
    </message>
    <message>
        <source>Pruning and recall against ε (Fig. 7)</source>
        <translation>Verwerfungsrate und Recall über ε (Abb. 7)</translation>
    </message>
    <message>
        <source>Pruning and recall against levels (Fig. 6)</source>
        <translation>Verwerfungsrate und Recall über Ebenen (Abb. 6)</translation>
    </message>
    <message>
        <source>Share of the first singular value (Fig. 2)</source>
        <translation>Anteil des ersten Singulärwerts (Abb. 2)</translation>
    </message>
    <message>
        <source>Feature components (Fig. 4)</source>
        <translation>Merkmalskomponenten (Abb. 4)</translation>
    </message>
    <message>
        <source>After a sweep: the share of takes pruned and the recall of the tree search for each ε; the dashed line is the applied ε</source>
        <translation>Nach einem Parameterdurchlauf: der Anteil verworfener Aufnahmen und der Recall der Baumsuche für jedes ε; die gestrichelte Linie ist das angewendete ε</translation>
    </message>
    <message>
        <source>After a sweep: pruning and recall for each number of tree levels; the dashed line is the applied count</source>
        <translation>Nach einem Parameterdurchlauf: Verwerfungsrate und Recall für jede Anzahl von Baumebenen; die gestrichelte Linie ist die angewendete Anzahl</translation>
    </message>
    <message>
        <source>After a sweep: how much of each take&apos;s motion its first singular vector carries</source>
        <translation>Nach einem Parameterdurchlauf: wie viel der Bewegung jeder Aufnahme ihr erster Singulärvektor trägt</translation>
    </message>
    <message>
        <source>After a sweep: how the takes&apos; feature components spread, one line per component</source>
        <translation>Nach einem Parameterdurchlauf: wie die Merkmalskomponenten der Aufnahmen streuen, eine Linie je Komponente</translation>
    </message>
    <message>
        <source>&lt;font color=&apos;#a16207&apos;&gt;&lt;b&gt;Edited, not applied&lt;/b&gt;&lt;/font&gt;: the index still uses the library&apos;s parameters.</source>
        <translation>&lt;font color=&apos;#a16207&apos;&gt;&lt;b&gt;Geändert, nicht angewendet&lt;/b&gt;&lt;/font&gt;: Der Index verwendet noch die Parameter der Bibliothek.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Applied&lt;/b&gt;: the library&apos;s index uses these parameters.</source>
        <translation>&lt;b&gt;Angewendet&lt;/b&gt;: Der Index der Bibliothek verwendet diese Parameter.</translation>
    </message>
    <message>
        <source>For %1% recall: δ %2, ε = %3 prunes %4% (recall %5%) on this library. Apply to use it.</source>
        <translation>Für %1 % Recall: δ %2, ε = %3 verwirft auf dieser Bibliothek %4 % (Recall %5 %). Wenden Sie die Einstellung an, um sie zu verwenden.</translation>
    </message>
    <message>
        <source>quantile %1</source>
        <translation>Quantil %1</translation>
    </message>
    <message>
        <source>largest spread</source>
        <translation>größte Streuung</translation>
    </message>
    <message>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <source>The last rebuild failed: %1</source>
        <translation>Der letzte Neuaufbau ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>ε</source>
        <translation>ε</translation>
    </message>
    <message>
        <source>levels</source>
        <translation>Ebenen</translation>
    </message>
    <message>
        <source>σ₁/Σσ</source>
        <translation>σ₁/Σσ</translation>
    </message>
    <message>
        <source>z%1</source>
        <translation>z%1</translation>
    </message>
    <message>
        <source>Sweep cancelled: the charts show what was measured.</source>
        <translation>Parameterdurchlauf abgebrochen: Die Diagramme zeigen, was gemessen wurde.</translation>
    </message>
    <message>
        <source>off (Ψ&apos;s order)</source>
        <translation>aus (Reihenfolge nach Ψ)</translation>
    </message>
    <message>
        <source>best </source>
        <translation>beste </translation>
    </message>
    <message>
        <source>Second opinion by DTW</source>
        <translation>Zweite Meinung durch DTW</translation>
    </message>
    <message>
        <source>Second opinion</source>
        <translation>Zweite Meinung</translation>
    </message>
    <message>
        <source>Compare this many of Ψ&apos;s best matches with the motion frame by frame (dynamic time warping) and put the nearest first. The verdict then judges that label, and its score also reads DTW over Ψ&apos;s ten best (docs/verdict.md). Five was chosen on a signer&apos;s earlier sessions, where it gained about a point of right answers, and gained about three on a later session (docs/results.md). Five DTWs cost well under a millisecond per query for gloves, a few milliseconds for long body-capture takes.</source>
        <translation>So viele der besten Treffer nach Ψ Bild für Bild mit der Bewegung vergleichen (Dynamic Time Warping) und den nächsten zuerst zeigen. Das Urteil bewertet dann diese Bezeichnung, und sein Wert liest auch DTW über die zehn besten nach Ψ (docs/verdict.md). Fünf wurde an früheren Sitzungen eines Gebärdenden gewählt, wo es etwa einen Punkt richtiger Antworten brachte, und brachte etwa drei an einer späteren Sitzung (docs/results.md). Fünf DTW-Vergleiche kosten bei Handschuhen weit unter einer Millisekunde je Abfrage, bei langen Körperaufnahmen einige Millisekunden.</translation>
    </message>
    <message>
        <source> % of the longer take</source>
        <translation> % der längeren Aufnahme</translation>
    </message>
    <message>
        <source>DTW band</source>
        <translation>DTW-Band</translation>
    </message>
    <message>
        <source>How far DTW may shift one take&apos;s frames against the other&apos;s (a Sakoe–Chiba band; it always reaches the difference of their lengths). 10% was chosen on a signer&apos;s earlier sessions: 5% lost right answers, 20% and 30% gained none and cost more time (docs/results.md).</source>
        <translation>Wie weit DTW die Frames einer Aufnahme gegen die der anderen verschieben darf (ein Sakoe–Chiba-Band; es reicht immer bis zum Unterschied ihrer Längen). 10 % wurden auf früheren Sitzungen eines Gebärdenden gewählt: 5 % verloren richtige Antworten, 20 % und 30 % gewannen keine und kosteten mehr Zeit (docs/results.md).</translation>
    </message>
    <message>
        <source>off (values alone)</source>
        <translation>aus (nur die Werte)</translation>
    </message>
    <message>
        <source>rates × </source>
        <translation>Raten × </translation>
    </message>
    <message>
        <source>DTW on rates of change</source>
        <translation>DTW auf Änderungsraten</translation>
    </message>
    <message>
        <source>With a weight above 0, DTW also compares how fast each channel changes, the rates scaled to the library&apos;s spread of them times this weight. Off by default: on a signer&apos;s earlier sessions weight 1 gained under a point of right answers but cost the Practice tab&apos;s grades of cut attempts (docs/results.md, &quot;DTW on values and rates&quot;); DTW takes about twice as long.</source>
        <translation>Mit einem Gewicht über 0 vergleicht DTW auch, wie schnell sich jeder Kanal ändert; die Raten werden auf ihre Streuung in der Bibliothek mal dieses Gewicht skaliert. Standardmäßig aus: auf früheren Sitzungen eines Gebärdenden gewann Gewicht 1 weniger als einen Punkt richtiger Antworten, kostete aber auf dem Tab „Übung“ Bewertungen geschnittener Versuche (docs/results.md, &quot;DTW on values and rates&quot;); DTW dauert etwa doppelt so lange.</translation>
    </message>
    <message>
        <source>DTW rates</source>
        <translation>DTW-Raten</translation>
    </message>
    <message>
        <source>Centred, and each channel scaled by how much it moves in the take</source>
        <translation>Zentriert, und jeder Kanal nach seiner Bewegung in der Aufnahme skaliert</translation>
    </message>
</context>
<context>
    <name>motiondex::WelcomeDialog</name>
    <message>
        <source>Welcome to MotionDex</source>
        <translation>Willkommen bei MotionDex</translation>
    </message>
    <message>
        <source>Welcome</source>
        <translation>Willkommen</translation>
    </message>
    <message>
        <source>What the demo library is and how to make your own</source>
        <translation>Was die Demo-Bibliothek ist und wie Sie Ihre eigene anlegen</translation>
    </message>
    <message>
        <source>Open the &amp;user guide</source>
        <translation>&amp;Benutzerhandbuch öffnen</translation>
    </message>
    <message>
        <source>Open the user guide</source>
        <translation>Benutzerhandbuch öffnen</translation>
    </message>
    <message>
        <source>Open the user guide, which walks through a first session (F1)</source>
        <translation>Das Benutzerhandbuch öffnen, das durch eine erste Sitzung führt (F1)</translation>
    </message>
    <message>
        <source>&amp;New library…</source>
        <translation>&amp;Neue Bibliothek…</translation>
    </message>
    <message>
        <source>New library</source>
        <translation>Neue Bibliothek</translation>
    </message>
    <message>
        <source>Create an empty library of your own (Ctrl+N)</source>
        <translation>Eine eigene, leere Bibliothek anlegen (Strg+N)</translation>
    </message>
    <message>
        <source>&amp;Import takes…</source>
        <translation>Aufnahmen &amp;importieren…</translation>
    </message>
    <message>
        <source>Import takes</source>
        <translation>Aufnahmen importieren</translation>
    </message>
    <message>
        <source>Import take files into the open library (Ctrl+I)</source>
        <translation>Aufnahmedateien in die geöffnete Bibliothek importieren (Strg+I)</translation>
    </message>
    <message>
        <source>&amp;Start with the demo</source>
        <translation>Mit der &amp;Demo beginnen</translation>
    </message>
    <message>
        <source>Start with the demo</source>
        <translation>Mit der Demo beginnen</translation>
    </message>
    <message>
        <source>Close this welcome and try the demo library; Help ▸ Welcome shows it again</source>
        <translation>Diese Begrüßung schließen und die Demo-Bibliothek ausprobieren; Hilfe ▸ Willkommen zeigt sie wieder</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Welcome to MotionDex&lt;/h2&gt;&lt;p&gt;MotionDex keeps &lt;b&gt;takes&lt;/b&gt; (recordings of a data glove or of body motion capture) in a &lt;b&gt;library&lt;/b&gt;, each with a label such as the sign it shows, and tells you which enrolled motion a new attempt is most like.&lt;/p&gt;&lt;p&gt;&lt;b&gt;The demo library&lt;/b&gt;, the default library at the first start, holds 48 synthetic glove gestures (six takes each of wave, point, fist, pinch, thumbs-up, ok, open and grab), made on this computer at the first start. Try it: on the &lt;i&gt;Record &amp;amp; match&lt;/i&gt; tab press &lt;b&gt;F5&lt;/b&gt; to replay a demo gesture as if a glove were moving, and watch the match list and the verdict. In the &lt;i&gt;Library&lt;/i&gt; tab, select a take and press &lt;b&gt;Ctrl+M&lt;/b&gt; to match it.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Your own library&lt;/b&gt;: &lt;i&gt;File ▸ New library…&lt;/i&gt; (Ctrl+N) creates an empty one. Import your recordings with &lt;i&gt;File ▸ Import files…&lt;/i&gt; (Ctrl+I) or &lt;i&gt;Import folder…&lt;/i&gt;: the label comes from the file name (or the folder, see &lt;i&gt;File ▸ Import options…&lt;/i&gt;). Or record with a glove on the &lt;i&gt;Record &amp;amp; match&lt;/i&gt; tab, trim, label and &lt;b&gt;Enroll&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;The &lt;b&gt;user guide&lt;/b&gt; (F1) walks through a first session. &lt;b&gt;Shift+F1&lt;/b&gt; and a click on any control explains it.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Willkommen bei MotionDex&lt;/h2&gt;&lt;p&gt;MotionDex bewahrt &lt;b&gt;Aufnahmen&lt;/b&gt; (Aufzeichnungen eines Datenhandschuhs oder von Motion Capture des Körpers) in einer &lt;b&gt;Bibliothek&lt;/b&gt; auf, jede mit einer Bezeichnung, etwa der Gebärde, die sie zeigt, und sagt Ihnen, welcher eingelernten Bewegung ein neuer Versuch am ähnlichsten ist.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Die Demo-Bibliothek&lt;/b&gt;, beim ersten Start die Standardbibliothek, enthält 48 synthetische Handschuhgesten (je sechs Aufnahmen von wave, point, fist, pinch, thumbs-up, ok, open und grab), die beim ersten Start auf diesem Computer erzeugt wurden. Probieren Sie es aus: Drücken Sie im Tab &lt;i&gt;Aufzeichnung &amp;amp; Abgleich&lt;/i&gt; &lt;b&gt;F5&lt;/b&gt;, um eine Demo-Geste wiederzugeben, als bewegte sich ein Handschuh, und beobachten Sie die Trefferliste und das Urteil. Wählen Sie im Tab &lt;i&gt;Bibliothek&lt;/i&gt; eine Aufnahme aus und drücken Sie &lt;b&gt;Strg+M&lt;/b&gt;, um sie abzugleichen.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Ihre eigene Bibliothek&lt;/b&gt;: &lt;i&gt;Datei ▸ Neue Bibliothek…&lt;/i&gt; (Strg+N) legt eine leere an. Importieren Sie Ihre Aufzeichnungen mit &lt;i&gt;Datei ▸ Dateien importieren…&lt;/i&gt; (Strg+I) oder &lt;i&gt;Ordner importieren…&lt;/i&gt;: Die Bezeichnung kommt aus dem Dateinamen (oder aus dem Ordner, siehe &lt;i&gt;Datei ▸ Importoptionen…&lt;/i&gt;). Oder zeichnen Sie im Tab &lt;i&gt;Aufzeichnung &amp;amp; Abgleich&lt;/i&gt; mit einem Handschuh auf, schneiden Sie zu, vergeben Sie eine Bezeichnung und klicken Sie auf &lt;b&gt;Einlernen&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;Das &lt;b&gt;Benutzerhandbuch&lt;/b&gt; (F1) führt durch eine erste Sitzung. &lt;b&gt;Umschalt+F1&lt;/b&gt; und ein Klick auf ein beliebiges Bedienelement erklärt es.&lt;/p&gt;</translation>
    </message>
</context>
</TS>
