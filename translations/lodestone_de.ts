<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>DatabaseExport</name>
    <message>
        <source>CSV (*.csv);;JSON (*.json);;GeoJSON (*.geojson);;GeoPackage (*.gpkg)</source>
        <translation>CSV (*.csv);;JSON (*.json);;GeoJSON (*.geojson);;GeoPackage (*.gpkg)</translation>
    </message>
    <message>
        <source>fingerprints</source>
        <translation>Fingerabdrücke</translation>
    </message>
    <message>
        <source>No site is open.</source>
        <translation>Kein Standort ist geöffnet.</translation>
    </message>
    <message>
        <source>%1: choose a file ending in .csv, .json, .geojson or .gpkg.</source>
        <translation>%1: Wählen Sie eine Datei mit der Endung .csv, .json, .geojson oder .gpkg.</translation>
    </message>
    <message>
        <source>%1 has no geo-reference, and GeoJSON coordinates are longitude and latitude. Set one on the Floor plan page (Geo-reference…), or export as GeoPackage, which keeps the site&apos;s metres.</source>
        <translation>%1 hat keine Georeferenz, und GeoJSON-Koordinaten sind Längen- und Breitengrade. Legen Sie eine auf der Seite Grundriss fest (Georeferenz…) oder exportieren Sie als GeoPackage, das die Meter des Standorts beibehält.</translation>
    </message>
    <message>
        <source>Exported 1 fingerprint of %1 to %2.</source>
        <translation>1 Fingerabdruck von %1 nach %2 exportiert.</translation>
    </message>
    <message>
        <source>Exported %1 fingerprints of %2 to %3.</source>
        <translation>%1 Fingerabdrücke von %2 nach %3 exportiert.</translation>
    </message>
</context>
<context>
    <name>HeatmapExport</name>
    <message>
        <source>%1 could not be written (check the folder exists and is writable).</source>
        <translation>%1 konnte nicht geschrieben werden (prüfen Sie, ob der Ordner existiert und beschreibbar ist).</translation>
    </message>
</context>
<context>
    <name>PlanAxesItem</name>
    <message>
        <source>Site origin (x = 0, y = 0) and axes</source>
        <translation>Standortursprung (x = 0, y = 0) und Achsen</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source>y</source>
        <translation>y</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>Lodestone projects (*.lodestone);;All files (*)</source>
        <translation>Lodestone-Projekte (*.lodestone);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Auto (detect from the first lines)</source>
        <translation>Automatisch (aus den ersten Zeilen erkennen)</translation>
    </message>
    <message>
        <source>Shimmer3 (BtStream)</source>
        <translation>Shimmer3 (BtStream)</translation>
    </message>
    <message>
        <source>MotionCal / Adafruit (Raw:, Uni:)</source>
        <translation>MotionCal / Adafruit (Raw:, Uni:)</translation>
    </message>
    <message>
        <source>VectorNav $VNYMR</source>
        <translation>VectorNav $VNYMR</translation>
    </message>
    <message>
        <source>Labelled X: Y: Z: lines</source>
        <translation>Beschriftete Zeilen X: Y: Z:</translation>
    </message>
    <message>
        <source>Numeric columns (uT)</source>
        <translation>Numerische Spalten (uT)</translation>
    </message>
    <message>
        <source>Static test (*.json);;All files (*)</source>
        <translation>Statischer Test (*.json);;Alle Dateien (*)</translation>
    </message>
</context>
<context>
    <name>Survey</name>
    <message>
        <source>(%1, %2) m</source>
        <translation>(%1, %2) m</translation>
    </message>
    <message>
        <source>Re-capture %1</source>
        <translation>%1 erneut erfassen</translation>
    </message>
    <message>
        <source>Capture %1</source>
        <translation>%1 erfassen</translation>
    </message>
    <message>
        <source>Delete %1</source>
        <translation>%1 löschen</translation>
    </message>
    <message>
        <source>Delete fingerprint</source>
        <translation>Fingerabdruck löschen</translation>
    </message>
    <message>
        <source>Edit note</source>
        <translation>Notiz bearbeiten</translation>
    </message>
    <message>
        <source>Record walk %1</source>
        <translation>Begehung %1 aufzeichnen</translation>
    </message>
</context>
<context>
    <name>lodestone::app::CalibrationCoverageView</name>
    <message>
        <source>Coverage: %1 of %2 sphere regions filled</source>
        <translation>Abdeckung: %1 von %2 Kugelbereichen gefüllt</translation>
    </message>
    <message>
        <source>Coverage: %1 of %2 circle sectors filled</source>
        <translation>Abdeckung: %1 von %2 Kreissektoren gefüllt</translation>
    </message>
    <message>
        <source>longitude 0°</source>
        <translation>Länge 0°</translation>
    </message>
    <message>
        <source>360°</source>
        <translation>360°</translation>
    </message>
    <message>
        <source>top row: field along +z&apos;, bottom: −z&apos;</source>
        <translation>obere Reihe: Feld entlang +z&apos;, untere: −z&apos;</translation>
    </message>
</context>
<context>
    <name>lodestone::app::CalibrationLightsView</name>
    <message>
        <source>(good &lt; %1 %)</source>
        <translation>(gut &lt; %1 %)</translation>
    </message>
    <message>
        <source>Acceptable: all four metrics good</source>
        <translation>Akzeptabel: alle vier Kennwerte gut</translation>
    </message>
    <message>
        <source>Not acceptable yet</source>
        <translation>Noch nicht akzeptabel</translation>
    </message>
</context>
<context>
    <name>lodestone::app::CalibrationPage</name>
    <message>
        <source>%1. %2</source>
        <translation>%1. %2</translation>
    </message>
    <message>
        <source>Quality</source>
        <translation>Qualität</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Use the soft-iron matrix for compass headings only</source>
        <translation>Soft-Iron-Matrix nur für Kompasskurse verwenden</translation>
    </message>
    <message>
        <source>Survey and localization data always get the hard-iron correction only: the building&apos;s soft-iron distortions are what localization measures.</source>
        <translation>Vermessungs- und Lokalisierungsdaten erhalten immer nur die Hard-Iron-Korrektur: Die Soft-Iron-Verzerrungen des Gebäudes sind genau das, was die Lokalisierung misst.</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Rotate</source>
        <translation>Drehen</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Prüfen</translation>
    </message>
    <message>
        <source>Back to rotating</source>
        <translation>Zurück zum Drehen</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Speichern</translation>
    </message>
    <message>
        <source>Send calibration</source>
        <translation>Kalibrierung senden</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Sensor: %1 (%2)%3</source>
        <translation>Sensor: %1 (%2)%3</translation>
    </message>
    <message>
        <source>, calibrated</source>
        <translation>, kalibriert</translation>
    </message>
    <message>
        <source>, not calibrated</source>
        <translation>, nicht kalibriert</translation>
    </message>
    <message>
        <source>No sensor connected.</source>
        <translation>Kein Sensor verbunden.</translation>
    </message>
    <message>
        <source>Store this calibration in the device (MotionCal firmware)</source>
        <translation>Diese Kalibrierung im Gerät speichern (MotionCal-Firmware)</translation>
    </message>
    <message>
        <source>Only MotionCal-firmware devices can store a calibration</source>
        <translation>Nur Geräte mit MotionCal-Firmware können eine Kalibrierung speichern</translation>
    </message>
    <message>
        <source>No fit yet: %1</source>
        <translation>Noch keine Anpassung: %1</translation>
    </message>
    <message>
        <source>The fit appears here after rotating.</source>
        <translation>Die Anpassung erscheint hier nach dem Drehen.</translation>
    </message>
    <message>
        <source>unknown (rotation axis)</source>
        <translation>unbekannt (Drehachse)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Model:&lt;/b&gt; %1 (%2 samples)&lt;br&gt;&lt;i&gt;%3&lt;/i&gt;&lt;br&gt;</source>
        <translation>&lt;b&gt;Modell:&lt;/b&gt; %1 (%2 Messwerte)&lt;br&gt;&lt;i&gt;%3&lt;/i&gt;&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Offset (µT):&lt;/b&gt; x&apos; %1, y&apos; %2, z&apos; %3&lt;br&gt;</source>
        <translation>&lt;b&gt;Offset (µT):&lt;/b&gt; x&apos; %1, y&apos; %2, z&apos; %3&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Field:&lt;/b&gt; %1 µT&lt;br&gt;</source>
        <translation>&lt;b&gt;Feld:&lt;/b&gt; %1 µT&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Soft-iron matrix:&lt;/b&gt;&lt;br&gt;&lt;tt&gt;</source>
        <translation>&lt;b&gt;Soft-Iron-Matrix:&lt;/b&gt;&lt;br&gt;&lt;tt&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Residuals:&lt;/b&gt; RMS %1 µT (fit error %2 %)</source>
        <translation>&lt;b&gt;Residuen:&lt;/b&gt; RMS %1 µT (Anpassungsfehler %2 %)</translation>
    </message>
    <message>
        <source>, max %1 µT</source>
        <translation>, max. %1 µT</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;b&gt;Not acceptable:&lt;/b&gt; %1</source>
        <translation>&lt;br&gt;&lt;b&gt;Nicht akzeptabel:&lt;/b&gt; %1</translation>
    </message>
    <message>
        <source>; </source>
        <translation>; </translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;b&gt;Saved&lt;/b&gt; to the project and this sensor&apos;s settings.</source>
        <translation>&lt;br&gt;&lt;b&gt;Gespeichert&lt;/b&gt; im Projekt und in den Einstellungen dieses Sensors.</translation>
    </message>
</context>
<context>
    <name>lodestone::app::CalibrationProjectionView</name>
    <message>
        <source>%1 – %2 plane</source>
        <translation>%1–%2-Ebene</translation>
    </message>
    <message>
        <source>%1 (µT)</source>
        <translation>%1 (µT)</translation>
    </message>
    <message>
        <source>after calibration</source>
        <translation>nach der Kalibrierung</translation>
    </message>
    <message>
        <source>before (raw)</source>
        <translation>vorher (roh)</translation>
    </message>
    <message>
        <source>raw samples</source>
        <translation>Rohmesswerte</translation>
    </message>
</context>
<context>
    <name>lodestone::app::ErrorCdfChart</name>
    <message>
        <source>Cumulative distribution of the localization error</source>
        <translation>Kumulative Verteilung des Lokalisierungsfehlers</translation>
    </message>
    <message>
        <source>Error [m]</source>
        <translation>Fehler [m]</translation>
    </message>
    <message>
        <source>Test positions [%]</source>
        <translation>Testpositionen [%]</translation>
    </message>
</context>
<context>
    <name>lodestone::app::EvaluationPage</name>
    <message>
        <source>Localization accuracy (paper, Tables IX–X)</source>
        <translation>Lokalisierungsgenauigkeit (Artikel, Tabellen IX–X)</translation>
    </message>
    <message>
        <source>Field variation over the site (Tables VII–VIII)</source>
        <translation>Feldvariation über den Standort (Tabellen VII–VIII)</translation>
    </message>
    <message>
        <source>Leave one out</source>
        <translation>Leave-one-out</translation>
    </message>
    <message>
        <source>Include self (paper)</source>
        <translation>Selbst einschließen (Artikel)</translation>
    </message>
    <message>
        <source>Leave one out: each test fingerprint is removed from the database it is located against.
Include self: it stays in, as in the paper&apos;s feasibility tests.</source>
        <translation>Leave-one-out: Jeder Test-Fingerabdruck wird aus der Datenbank entfernt, gegen die er lokalisiert wird.
Selbst einschließen: Er bleibt enthalten, wie in den Machbarkeitstests des Artikels.</translation>
    </message>
    <message>
        <source>Room known</source>
        <translation>Raum bekannt</translation>
    </message>
    <message>
        <source>Compare only with fingerprints in the test position&apos;s room (Table X)</source>
        <translation>Nur mit Fingerabdrücken im Raum der Testposition vergleichen (Tabelle X)</translation>
    </message>
    <message>
        <source>Standard deviation of the measurement model&apos;s Gaussian kernel (paper, Sec. III-A: 2 µT)</source>
        <translation>Standardabweichung des Gauß-Kerns des Messmodells (Artikel, Abschn. III-A: 2 µT)</translation>
    </message>
    <message>
        <source>Protocol:</source>
        <translation>Protokoll:</translation>
    </message>
    <message>
        <source>σ:</source>
        <translation>σ:</translation>
    </message>
    <message>
        <source>%1 test positions; estimate: weighted mean of all fingerprint positions (paper, equation 8).</source>
        <translation>%1 Testpositionen; Schätzung: gewichtetes Mittel aller Fingerabdruckpositionen (Artikel, Gleichung 8).</translation>
    </message>
</context>
<context>
    <name>lodestone::app::FloorPlanPage</name>
    <message>
        <source>Move the mouse over the plan to read the field; drag to pan, wheel to zoom.</source>
        <translation>Bewegen Sie die Maus über den Plan, um das Feld abzulesen; ziehen zum Verschieben, Mausrad zum Zoomen.</translation>
    </message>
    <message>
        <source>Cells</source>
        <translation>Zellen</translation>
    </message>
    <message>
        <source>Interpolated (IDW)</source>
        <translation>Interpoliert (IDW)</translation>
    </message>
    <message>
        <source>Auto range</source>
        <translation>Automatischer Bereich</translation>
    </message>
    <message>
        <source>Off: a fixed colour scale, to compare sites or surveys</source>
        <translation>Aus: feste Farbskala, um Standorte oder Vermessungen zu vergleichen</translation>
    </message>
    <message>
        <source>Reverse colours</source>
        <translation>Farben umkehren</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Einpassen</translation>
    </message>
    <message>
        <source>Show the whole site (or double-click the plan)</source>
        <translation>Den ganzen Standort zeigen (oder auf den Plan doppelklicken)</translation>
    </message>
    <message>
        <source>Component:</source>
        <translation>Komponente:</translation>
    </message>
    <message>
        <source>Map:</source>
        <translation>Karte:</translation>
    </message>
    <message>
        <source>%1 of %2 cells changed by more than %3 %4</source>
        <translation>%1 von %2 Zellen um mehr als %3 %4 verändert</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <source>Mark where each fingerprint was measured</source>
        <translation>Markieren, wo jeder Fingerabdruck gemessen wurde</translation>
    </message>
    <message>
        <source>Opacity of the field map over the plan</source>
        <translation>Deckkraft der Feldkarte über dem Plan</translation>
    </message>
    <message>
        <source>Show this survey minus another survey of the same site, per grid cell (paper, Figures 9–10)</source>
        <translation>Diese Vermessung minus eine andere Vermessung desselben Standorts zeigen, je Rasterzelle (Artikel, Abbildungen 9–10)</translation>
    </message>
    <message>
        <source>Cells whose change exceeds this are outlined in red</source>
        <translation>Zellen, deren Änderung diesen Wert überschreitet, werden rot umrandet</translation>
    </message>
    <message>
        <source>Export PNG…</source>
        <translation>PNG exportieren…</translation>
    </message>
    <message>
        <source>Save the plan, the map, the legend and the scale bar as one image</source>
        <translation>Plan, Karte, Legende und Maßstabsleiste als ein Bild speichern</translation>
    </message>
    <message>
        <source>Export heatmap</source>
        <translation>Heatmap exportieren</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <source>Cannot export the heatmap</source>
        <translation>Die Heatmap kann nicht exportiert werden</translation>
    </message>
    <message>
        <source>Map opacity:</source>
        <translation>Kartendeckkraft:</translation>
    </message>
    <message>
        <source>Compare with:</source>
        <translation>Vergleichen mit:</translation>
    </message>
    <message>
        <source>— (field map)</source>
        <translation>— (Feldkarte)</translation>
    </message>
    <message>
        <source>Remove this obstacle</source>
        <translation>Dieses Hindernis entfernen</translation>
    </message>
    <message>
        <source>Remove room %1</source>
        <translation>Raum %1 entfernen</translation>
    </message>
    <message>
        <source>%1 minus %2</source>
        <translation>%1 minus %2</translation>
    </message>
    <message>
        <source>difference per cell</source>
        <translation>Differenz je Zelle</translation>
    </message>
    <message>
        <source>cell map</source>
        <translation>Zellenkarte</translation>
    </message>
    <message>
        <source>interpolated (IDW)</source>
        <translation>interpoliert (IDW)</translation>
    </message>
    <message>
        <source>%1 — %2, %3</source>
        <translation>%1 — %2, %3</translation>
    </message>
    <message>
        <source>x %1 m, y %2 m</source>
        <translation>x %1 m, y %2 m</translation>
    </message>
    <message>
        <source> — %1 = %2 %3</source>
        <translation> — %1 = %2 %3</translation>
    </message>
    <message>
        <source>Gaussian process</source>
        <translation>Gauß-Prozess</translation>
    </message>
    <message>
        <source>Gaussian process: uncertainty (sd)</source>
        <translation>Gauß-Prozess: Unsicherheit (SD)</translation>
    </message>
    <message>
        <source>Cells: each fingerprint fills its grid cell (paper, Figure 7).
Interpolated: inverse-distance weighting, never extrapolated past 2 m.
Gaussian process: the field predicted between the fingerprints, with its
uncertainty: the sd view shows where the map is weak and needs more cells.</source>
        <translation>Zellen: jeder Fingerabdruck füllt seine Rasterzelle (Artikel, Abbildung 7).
Interpoliert: inverse Distanzgewichtung, nie über 2 m hinaus extrapoliert.
Gauß-Prozess: das zwischen den Fingerabdrücken vorhergesagte Feld mit seiner
Unsicherheit: die SD-Ansicht zeigt, wo die Karte schwach ist und mehr Zellen braucht.</translation>
    </message>
    <message numerus="yes">
        <source>%n changed region(s) circled: fingerprints the other survey&apos;s map does not explain (|z| &gt; %1)</source>
        <translation>
            <numerusform>%n veränderter Bereich eingekreist: Fingerabdrücke, die die Karte der anderen Erfassung nicht erklärt (|z| &gt; %1)</numerusform>
            <numerusform>%n veränderte Bereiche eingekreist: Fingerabdrücke, die die Karte der anderen Erfassung nicht erklärt (|z| &gt; %1)</numerusform>
        </translation>
    </message>
    <message>
        <source>difference of the Gaussian-process maps</source>
        <translation>Differenz der Gauß-Prozess-Karten</translation>
    </message>
    <message>
        <source>Gaussian-process uncertainty</source>
        <translation>Unsicherheit des Gauß-Prozesses</translation>
    </message>
    <message>
        <source>Gaussian-process map</source>
        <translation>Gauß-Prozess-Karte</translation>
    </message>
    <message>
        <source> — sd of %1 = %2 %3</source>
        <translation> — SD von %1 = %2 %3</translation>
    </message>
    <message>
        <source>No other site of this project surveys this floor (their rooms or surveyed cells overlap by less than half), so there is nothing to compare with.</source>
        <translation>Kein anderer Standort dieses Projekts vermisst dieses Stockwerk (ihre Räume oder vermessenen Zellen überlappen zu weniger als der Hälfte), daher gibt es nichts zu vergleichen.</translation>
    </message>
</context>
<context>
    <name>lodestone::app::FloorPlanTools</name>
    <message>
        <source>Import plan…</source>
        <translation>Plan importieren…</translation>
    </message>
    <message>
        <source>A PNG or JPEG image, or the first page of a PDF</source>
        <translation>Ein PNG- oder JPEG-Bild oder die erste Seite einer PDF</translation>
    </message>
    <message>
        <source>A PNG or JPEG image (this build cannot read PDF: export the page as PNG)</source>
        <translation>Ein PNG- oder JPEG-Bild (dieser Build kann kein PDF lesen: exportieren Sie die Seite als PNG)</translation>
    </message>
    <message>
        <source>Pan</source>
        <translation>Verschieben</translation>
    </message>
    <message>
        <source>Drag to pan, wheel to zoom, double-click to fit</source>
        <translation>Ziehen zum Verschieben, Mausrad zum Zoomen, Doppelklick zum Einpassen</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Maßstab</translation>
    </message>
    <message>
        <source>Click both ends of a long known distance, then type it</source>
        <translation>Klicken Sie auf beide Enden einer langen bekannten Strecke und geben Sie dann deren Länge ein</translation>
    </message>
    <message>
        <source>Origin</source>
        <translation>Ursprung</translation>
    </message>
    <message>
        <source>Click the point that becomes x = 0, y = 0 (x right, y up)</source>
        <translation>Klicken Sie auf den Punkt, der x = 0, y = 0 wird (x nach rechts, y nach oben)</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Raum</translation>
    </message>
    <message>
        <source>Click the corners of a room; Finish (or click the first corner) closes it</source>
        <translation>Klicken Sie auf die Ecken eines Raums; Fertigstellen (oder ein Klick auf die erste Ecke) schließt ihn</translation>
    </message>
    <message>
        <source>Obstacle</source>
        <translation>Hindernis</translation>
    </message>
    <message>
        <source>Click two opposite corners of a cabinet or wardrobe: its cells are not surveyed</source>
        <translation>Klicken Sie auf zwei gegenüberliegende Ecken eines Schranks: Seine Zellen werden nicht vermessen</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <source>Undo %1</source>
        <translation>%1 rückgängig machen</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>Redo %1</source>
        <translation>%1 wiederholen</translation>
    </message>
    <message>
        <source>Grid:</source>
        <translation>Raster:</translation>
    </message>
    <message>
        <source>1 m (paper)</source>
        <translation>1 m (Artikel)</translation>
    </message>
    <message>
        <source>0.5 m (bedroom)</source>
        <translation>0,5 m (Schlafzimmer)</translation>
    </message>
    <message>
        <source>0.25 m</source>
        <translation>0,25 m</translation>
    </message>
    <message>
        <source>2 m</source>
        <translation>2 m</translation>
    </message>
    <message>
        <source>Survey grid cell size</source>
        <translation>Zellengröße des Vermessungsrasters</translation>
    </message>
    <message>
        <source>Grid offset: where a cell corner lies, in site metres</source>
        <translation>Rasterversatz: wo eine Zellenecke liegt, in Standortmetern</translation>
    </message>
    <message>
        <source>x </source>
        <translation>x </translation>
    </message>
    <message>
        <source>y </source>
        <translation>y </translation>
    </message>
    <message>
        <source>offset</source>
        <translation>Versatz</translation>
    </message>
    <message>
        <source>Plan:</source>
        <translation>Plan:</translation>
    </message>
    <message>
        <source>Opacity of the floor plan image</source>
        <translation>Deckkraft des Grundrissbilds</translation>
    </message>
    <message>
        <source>Distance:</source>
        <translation>Strecke:</translation>
    </message>
    <message>
        <source>Apply scale</source>
        <translation>Maßstab übernehmen</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Name:</translation>
    </message>
    <message>
        <source>Finish room</source>
        <translation>Raum fertigstellen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Drag to pan, wheel to zoom, double-click to fit.</source>
        <translation>Ziehen zum Verschieben, Mausrad zum Zoomen, Doppelklick zum Einpassen.</translation>
    </message>
    <message>
        <source>Scale: click point %1 of 2 at the ends of a long wall or corridor.</source>
        <translation>Maßstab: Klicken Sie Punkt %1 von 2 an den Enden einer langen Wand oder eines Flurs.</translation>
    </message>
    <message>
        <source>Scale: type the measured distance and apply.</source>
        <translation>Maßstab: Geben Sie die gemessene Strecke ein und übernehmen Sie sie.</translation>
    </message>
    <message>
        <source>Origin: click the point that becomes x = 0, y = 0.</source>
        <translation>Ursprung: Klicken Sie auf den Punkt, der x = 0, y = 0 wird.</translation>
    </message>
    <message numerus="yes">
        <source>Room: %n corner(s) placed; click the first corner or Finish to close.</source>
        <translation>
            <numerusform>Raum: %n Ecke gesetzt; klicken Sie auf die erste Ecke oder auf Fertigstellen, um ihn zu schließen.</numerusform>
            <numerusform>Raum: %n Ecken gesetzt; klicken Sie auf die erste Ecke oder auf Fertigstellen, um ihn zu schließen.</numerusform>
        </translation>
    </message>
    <message>
        <source>Obstacle: click one corner.</source>
        <translation>Hindernis: Klicken Sie auf eine Ecke.</translation>
    </message>
    <message>
        <source>Obstacle: click the opposite corner.</source>
        <translation>Hindernis: Klicken Sie auf die gegenüberliegende Ecke.</translation>
    </message>
    <message>
        <source>Click the two ends of the reference first.</source>
        <translation>Klicken Sie zuerst auf die beiden Enden der Referenz.</translation>
    </message>
    <message>
        <source>The two points are less than a pixel apart.</source>
        <translation>Die beiden Punkte liegen weniger als ein Pixel auseinander.</translation>
    </message>
    <message>
        <source>%1 px → %2 m/px</source>
        <translation>%1 px → %2 m/px</translation>
    </message>
    <message>
        <source>under 5 m</source>
        <translation>unter 5 m</translation>
    </message>
    <message>
        <source>%1 % of the plan width</source>
        <translation>%1 % der Planbreite</translation>
    </message>
    <message>
        <source> — short reference (%1): one pixel of click error is %2 % of the scale; use a long wall.</source>
        <translation> — kurze Referenz (%1): Ein Pixel Klickfehler entspricht %2 % des Maßstabs; verwenden Sie eine lange Wand.</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>Plan scale: %1 m/px (%2 px/m)</source>
        <translation>Planmaßstab: %1 m/px (%2 px/m)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Scale not set&lt;/b&gt;: use Scale before drawing</source>
        <translation>&lt;b&gt;Maßstab nicht gesetzt&lt;/b&gt;: Vor dem Zeichnen „Maßstab“ verwenden</translation>
    </message>
    <message>
        <source>No plan image</source>
        <translation>Kein Planbild</translation>
    </message>
    <message>
        <source>Import floor plan</source>
        <translation>Grundriss importieren</translation>
    </message>
    <message>
        <source>Floor %1</source>
        <translation>Etage %1</translation>
    </message>
    <message>
        <source>Add floor</source>
        <translation>Etage hinzufügen</translation>
    </message>
    <message>
        <source>Name of the new floor:</source>
        <translation>Name der neuen Etage:</translation>
    </message>
    <message>
        <source>Cannot add the floor</source>
        <translation>Die Etage kann nicht hinzugefügt werden</translation>
    </message>
    <message>
        <source>Floor “%1” was added and is now the current site. Import its floor plan image now?</source>
        <translation>Die Etage „%1“ wurde hinzugefügt und ist jetzt der aktuelle Standort. Jetzt ihr Grundrissbild importieren?</translation>
    </message>
    <message>
        <source>Add floor…</source>
        <translation>Etage hinzufügen…</translation>
    </message>
    <message>
        <source>Add another floor (site) to the project, with its own plan and survey</source>
        <translation>Eine weitere Etage (Standort) mit eigenem Grundriss und eigener Vermessung zum Projekt hinzufügen</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>Achse</translation>
    </message>
    <message>
        <source>After the origin: click a point along the site&apos;s +x axis (a long wall); the axes turn, nothing moves on the plan</source>
        <translation>Nach dem Ursprung: einen Punkt entlang der +x-Achse des Standorts anklicken (eine lange Wand); die Achsen drehen sich, auf dem Plan bewegt sich nichts</translation>
    </message>
    <message>
        <source>Axis: click a point in the direction the site&apos;s +x axis runs from the origin.</source>
        <translation>Achse: einen Punkt in der Richtung anklicken, in der die +x-Achse des Standorts vom Ursprung aus verläuft.</translation>
    </message>
    <message>
        <source>Geo-reference…</source>
        <translation>Georeferenz…</translation>
    </message>
    <message>
        <source>Latitude and longitude of the site origin and the bearing of +y, for GIS exports</source>
        <translation>Breiten- und Längengrad des Standortursprungs und die Richtung von +y, für GIS-Exporte</translation>
    </message>
    <message>
        <source>type it</source>
        <translation>eingeben</translation>
    </message>
    <message>
        <source>Type the measured distance between the two points first.</source>
        <translation>Geben Sie zuerst die gemessene Entfernung zwischen den beiden Punkten ein.</translation>
    </message>
    <message>
        <source>Type the measured distance between the two points.</source>
        <translation>Geben Sie die gemessene Entfernung zwischen den beiden Punkten ein.</translation>
    </message>
</context>
<context>
    <name>lodestone::app::FloorPlanView</name>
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
    <name>lodestone::app::GeoReferenceDialog</name>
    <message>
        <source>Geo-reference %1</source>
        <translation>Georeferenz von %1</translation>
    </message>
    <message>
        <source>Place the site on the globe so GeoJSON and GeoPackage exports are in longitude and latitude (WGS 84). Give the latitude and longitude of the site origin (x = 0, y = 0) and the bearing of the site&apos;s +y axis, in degrees clockwise from north.</source>
        <translation>Platzieren Sie den Standort auf dem Globus, damit GeoJSON- und GeoPackage-Exporte in Längen- und Breitengrad (WGS 84) vorliegen. Geben Sie Breiten- und Längengrad des Standortursprungs (x = 0, y = 0) und die Richtung der +y-Achse des Standorts an, in Grad im Uhrzeigersinn von Norden.</translation>
    </message>
    <message>
        <source>Origin latitude:</source>
        <translation>Breitengrad des Ursprungs:</translation>
    </message>
    <message>
        <source>Origin longitude:</source>
        <translation>Längengrad des Ursprungs:</translation>
    </message>
    <message>
        <source>Bearing of +y:</source>
        <translation>Richtung von +y:</translation>
    </message>
    <message>
        <source>Remove geo-reference</source>
        <translation>Georeferenz entfernen</translation>
    </message>
</context>
<context>
    <name>lodestone::app::Language</name>
    <message>
        <source>System default</source>
        <translation>Systemstandard</translation>
    </message>
</context>
<context>
    <name>lodestone::app::LocalizePage</name>
    <message>
        <source>log₁₀ posterior</source>
        <translation>log₁₀ A-posteriori</translation>
    </message>
    <message>
        <source>Posterior probability of each cell, log scale; cells below 10⁻¹⁰ are not drawn.</source>
        <translation>A-posteriori-Wahrscheinlichkeit jeder Zelle, logarithmisch; Zellen unter 10⁻¹⁰ werden nicht gezeichnet.</translation>
    </message>
    <message>
        <source>Active sensor: %1</source>
        <translation>Aktiver Sensor: %1</translation>
    </message>
    <message>
        <source>Active sensor (connect one on the Sensor page)</source>
        <translation>Aktiver Sensor (verbinden Sie einen auf der Seite „Sensor“)</translation>
    </message>
    <message>
        <source>Simulator walking “%1” at 1 m/s</source>
        <translation>Simulator läuft „%1“ mit 1 m/s ab</translation>
    </message>
    <message>
        <source>Simulator standing at a clicked point</source>
        <translation>Simulator steht an einem angeklickten Punkt</translation>
    </message>
    <message>
        <source>Replay of “%1”</source>
        <translation>Wiedergabe von „%1“</translation>
    </message>
    <message>
        <source>Click the plan to place the simulated device.</source>
        <translation>Klicken Sie auf den Plan, um das simulierte Gerät zu platzieren.</translation>
    </message>
    <message>
        <source>Drag to pan, wheel to zoom, double-click to fit.</source>
        <translation>Ziehen zum Verschieben, Mausrad zum Zoomen, Doppelklick zum Einpassen.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Comparing %1.&lt;/b&gt; %2</source>
        <translation>&lt;b&gt;Vergleich von %1.&lt;/b&gt; %2</translation>
    </message>
    <message>
        <source>Any room</source>
        <translation>Beliebiger Raum</translation>
    </message>
    <message>
        <source>No sensor is connected: connect one on the Sensor page first.</source>
        <translation>Kein Sensor verbunden: Verbinden Sie zuerst einen auf der Seite „Sensor“.</translation>
    </message>
    <message>
        <source>the simulator holds the device level at a fixed heading, facing +y as in the survey</source>
        <translation>der Simulator hält das Gerät waagerecht mit festem Kurs, in Richtung +y wie bei der Vermessung</translation>
    </message>
    <message>
        <source>you declared the device held level facing +y, as in the survey</source>
        <translation>Sie haben angegeben, dass das Gerät waagerecht in Richtung +y gehalten wird, wie bei der Vermessung</translation>
    </message>
    <message>
        <source>Restart</source>
        <translation>Neu starten</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Gestoppt</translation>
    </message>
    <message>
        <source>Streaming from %1</source>
        <translation>Datenstrom von %1</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Verbindung mit %1…</translation>
    </message>
    <message>
        <source>%1 failed</source>
        <translation>%1 fehlgeschlagen</translation>
    </message>
    <message>
        <source>Replay finished (%1)</source>
        <translation>Wiedergabe beendet (%1)</translation>
    </message>
    <message>
        <source>Stopped (%1)</source>
        <translation>Gestoppt (%1)</translation>
    </message>
    <message>
        <source>The simulator reads the demo house&apos;s synthetic field; a replay plays a recorded walk of this site back with its ground truth.</source>
        <translation>Der Simulator liest das synthetische Feld des Demohauses; eine Wiedergabe spielt eine aufgezeichnete Begehung dieses Standorts mit ihrer Ground Truth ab.</translation>
    </message>
    <message>
        <source>1×</source>
        <translation>1×</translation>
    </message>
    <message>
        <source>4×</source>
        <translation>4×</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>Sample rate of the simulated magnetometer</source>
        <translation>Abtastrate des simulierten Magnetometers</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Einpassen</translation>
    </message>
    <message>
        <source>Show the whole site (or double-click the plan)</source>
        <translation>Den ganzen Standort zeigen (oder auf den Plan doppelklicken)</translation>
    </message>
    <message>
        <source>Source:</source>
        <translation>Quelle:</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Geschwindigkeit:</translation>
    </message>
    <message>
        <source>Rate:</source>
        <translation>Rate:</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>Automatisch</translation>
    </message>
    <message>
        <source>F</source>
        <translation>F</translation>
    </message>
    <message>
        <source>H, Z</source>
        <translation>H, Z</translation>
    </message>
    <message>
        <source>X&apos;, Y&apos;, Z&apos;</source>
        <translation>X&apos;, Y&apos;, Z&apos;</translation>
    </message>
    <message>
        <source>Standard deviation of the measurement model (paper, Sec. III-A: 2 µT)</source>
        <translation>Standardabweichung des Messmodells (Artikel, Abschn. III-A: 2 µT)</translation>
    </message>
    <message>
        <source>Restrict the estimate to one room when it is known (paper, Table X)</source>
        <translation>Die Schätzung auf einen Raum beschränken, wenn er bekannt ist (Artikel, Tabelle X)</translation>
    </message>
    <message>
        <source>Orientation fixed as surveyed</source>
        <translation>Ausrichtung fest wie bei der Vermessung</translation>
    </message>
    <message>
        <source>The device is held level facing +y, as during the survey, so X&apos;, Y&apos;, Z&apos; can be compared directly.</source>
        <translation>Das Gerät wird waagerecht in Richtung +y gehalten, wie bei der Vermessung, sodass X&apos;, Y&apos;, Z&apos; direkt verglichen werden können.</translation>
    </message>
    <message>
        <source>Weighted mean</source>
        <translation>Gewichtetes Mittel</translation>
    </message>
    <message>
        <source>Best cell</source>
        <translation>Beste Zelle</translation>
    </message>
    <message>
        <source>Mean of %1 best</source>
        <translation>Mittel der %1 besten</translation>
    </message>
    <message>
        <source>Weighted mean of all cells (paper, equation (8)); the most probable cell; or the weighted mean of the best cells. An ambiguous posterior pulls the weighted mean towards the middle of the site.</source>
        <translation>Gewichtetes Mittel aller Zellen (Artikel, Gleichung (8)); die wahrscheinlichste Zelle; oder das gewichtete Mittel der besten Zellen. Eine mehrdeutige A-posteriori-Verteilung zieht das gewichtete Mittel zur Mitte des Standorts.</translation>
    </message>
    <message>
        <source>Components:</source>
        <translation>Komponenten:</translation>
    </message>
    <message>
        <source>Estimate:</source>
        <translation>Schätzung:</translation>
    </message>
    <message>
        <source>σ:</source>
        <translation>σ:</translation>
    </message>
    <message>
        <source>Room:</source>
        <translation>Raum:</translation>
    </message>
    <message>
        <source>Each reading is located on its own (the paper&apos;s Algorithm 1). Many places share the same field, so on a moving device the estimate can sit between them; the ellipse shows how unsure it is. To follow a walk, use tracking (lodestone-cli track: a particle filter with the device&apos;s motion).</source>
        <translation>Jede Messung wird einzeln lokalisiert (Algorithmus 1 des Artikels). Viele Orte haben dasselbe Feld, daher kann die Schätzung bei einem bewegten Gerät zwischen ihnen liegen; die Ellipse zeigt, wie unsicher sie ist. Um einem Weg zu folgen, verwenden Sie das Tracking (lodestone-cli track: ein Partikelfilter mit der Bewegung des Geräts).</translation>
    </message>
</context>
<context>
    <name>lodestone::app::LocalizeReadout</name>
    <message>
        <source>Position:</source>
        <translation>Position:</translation>
    </message>
    <message>
        <source>Best cell:</source>
        <translation>Beste Zelle:</translation>
    </message>
    <message>
        <source>95 % ellipse:</source>
        <translation>95-%-Ellipse:</translation>
    </message>
    <message>
        <source>Database:</source>
        <translation>Datenbank:</translation>
    </message>
    <message>
        <source>The fingerprints of the current site; choose the site in the tool bar.</source>
        <translation>Die Fingerabdrücke des aktuellen Standorts; wählen Sie den Standort in der Werkzeugleiste.</translation>
    </message>
    <message>
        <source>Reading</source>
        <translation>Messung</translation>
    </message>
    <message>
        <source>Database</source>
        <translation>Datenbank</translation>
    </message>
    <message>
        <source>Δ</source>
        <translation>Δ</translation>
    </message>
    <message>
        <source>The last reading and the best-matching cell of the database, in µT; the bold rows are the components being compared.</source>
        <translation>Die letzte Messung und die am besten passende Zelle der Datenbank, in µT; die fett gedruckten Zeilen sind die verglichenen Komponenten.</translation>
    </message>
    <message>
        <source>Now:</source>
        <translation>Aktuell:</translation>
    </message>
    <message>
        <source>Mean:</source>
        <translation>Mittel:</translation>
    </message>
    <message>
        <source>Samples:</source>
        <translation>Messwerte:</translation>
    </message>
    <message>
        <source>Rate:</source>
        <translation>Rate:</translation>
    </message>
    <message>
        <source>Cost:</source>
        <translation>Rechenzeit:</translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation>Schätzung</translation>
    </message>
    <message>
        <source>Reading vs database [µT]</source>
        <translation>Messung vs. Datenbank [µT]</translation>
    </message>
    <message>
        <source>Error to the true position</source>
        <translation>Fehler zur wahren Position</translation>
    </message>
    <message>
        <source>Processing</source>
        <translation>Verarbeitung</translation>
    </message>
    <message>
        <source>estimate</source>
        <translation>Schätzung</translation>
    </message>
    <message>
        <source>recent estimates</source>
        <translation>letzte Schätzungen</translation>
    </message>
    <message>
        <source>95 % uncertainty</source>
        <translation>95-%-Unsicherheit</translation>
    </message>
    <message>
        <source>best cells</source>
        <translation>beste Zellen</translation>
    </message>
    <message>
        <source>true position</source>
        <translation>wahre Position</translation>
    </message>
    <message>
        <source>true track</source>
        <translation>wahre Spur</translation>
    </message>
    <message numerus="yes">
        <source>%1, %n cell(s); comparing %2, σ %3 µT</source>
        <translation>
            <numerusform>%1, %n Zelle; Vergleich von %2, σ %3 µT</numerusform>
            <numerusform>%1, %n Zellen; Vergleich von %2, σ %3 µT</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 (%2 not localized)</source>
        <translation>%1 (%2 nicht lokalisiert)</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>%1 µs per sample</source>
        <translation>%1 µs pro Messwert</translation>
    </message>
    <message>
        <source>Waiting for samples…</source>
        <translation>Warte auf Messwerte…</translation>
    </message>
    <message>
        <source>x %1, y %2 m</source>
        <translation>x %1, y %2 m</translation>
    </message>
    <message>
        <source>(%1, %2)</source>
        <translation>(%1, %2)</translation>
    </message>
    <message>
        <source>(%1, %2) in %3</source>
        <translation>(%1, %2) in %3</translation>
    </message>
    <message>
        <source>semi-axes %1 × %2 m, %3°</source>
        <translation>Halbachsen %1 × %2 m, %3°</translation>
    </message>
    <message numerus="yes">
        <source>%1 over %n sample(s)</source>
        <translation>
            <numerusform>%1 über %n Messwert</numerusform>
            <numerusform>%1 über %n Messwerte</numerusform>
        </translation>
    </message>
    <message>
        <source>unknown: the source gives no true position</source>
        <translation>unbekannt: Die Quelle liefert keine wahre Position</translation>
    </message>
    <message>
        <source>⚠ Off the map: even the best match is %1 σ away. Outside the surveyed area, an uncalibrated sensor, or a changed room?</source>
        <translation>⚠ Außerhalb der Karte: Selbst die beste Übereinstimmung liegt %1 σ entfernt. Außerhalb des vermessenen Bereichs, ein unkalibrierter Sensor oder ein veränderter Raum?</translation>
    </message>
    <message>
        <source>✓ The reading fits the map: best match within %1 σ.</source>
        <translation>✓ Die Messung passt zur Karte: beste Übereinstimmung innerhalb von %1 σ.</translation>
    </message>
    <message>
        <source>⚠ Outside the map&apos;s band: F differs from the Gaussian-process map at the best match by %1 sd. Has the room changed since the survey, or does the sensor have an offset?</source>
        <translation>⚠ Außerhalb des Bands der Karte: F weicht an der besten Übereinstimmung um %1 SD von der Gauß-Prozess-Karte ab. Hat sich der Raum seit der Erfassung verändert, oder hat der Sensor einen Offset?</translation>
    </message>
</context>
<context>
    <name>lodestone::app::MainWindow</name>
    <message>
        <source>Site</source>
        <translation>Standort</translation>
    </message>
    <message>
        <source>Site: </source>
        <translation>Standort: </translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <source>Floor plan</source>
        <translation>Grundriss</translation>
    </message>
    <message>
        <source>Survey</source>
        <translation>Vermessung</translation>
    </message>
    <message>
        <source>Evaluation</source>
        <translation>Auswertung</translation>
    </message>
    <message>
        <source>Routes</source>
        <translation>Routen</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Bericht</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation>Statistik</translation>
    </message>
    <message>
        <source>Localize</source>
        <translation>Lokalisieren</translation>
    </message>
    <message>
        <source>SLAM</source>
        <translation>SLAM</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Speichern &amp;unter…</translation>
    </message>
    <message>
        <source>This build of Lodestone cannot read or write project files.</source>
        <translation>Dieser Build von Lodestone kann keine Projektdateien lesen oder schreiben.</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Einstellungen</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <source>Lodestone will use %1 the next time it starts.</source>
        <translation>Lodestone verwendet beim nächsten Start %1.</translation>
    </message>
    <message>
        <source>Cannot open project</source>
        <translation>Projekt kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Open project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <source>Save project as</source>
        <translation>Projekt speichern unter</translation>
    </message>
    <message>
        <source>Cannot save project</source>
        <translation>Projekt kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>%1 — Lodestone</source>
        <translation>%1 — Lodestone</translation>
    </message>
    <message>
        <source>No site</source>
        <translation>Kein Standort</translation>
    </message>
    <message>
        <source>Site %1 — 1 fingerprint</source>
        <translation>Standort %1 — 1 Fingerabdruck</translation>
    </message>
    <message>
        <source>Site %1 — %2 fingerprints</source>
        <translation>Standort %1 — %2 Fingerabdrücke</translation>
    </message>
    <message>
        <source>&amp;Export database…</source>
        <translation>Datenbank &amp;exportieren…</translation>
    </message>
    <message>
        <source>Write the current site&apos;s fingerprints as CSV, JSON, GeoJSON or GeoPackage</source>
        <translation>Die Fingerabdrücke des aktuellen Standorts als CSV, JSON, GeoJSON oder GeoPackage schreiben</translation>
    </message>
    <message>
        <source>Cannot export the database</source>
        <translation>Die Datenbank kann nicht exportiert werden</translation>
    </message>
    <message>
        <source>The project has no site.</source>
        <translation>Das Projekt hat keinen Standort.</translation>
    </message>
    <message>
        <source>Export database</source>
        <translation>Datenbank exportieren</translation>
    </message>
    <message>
        <source>Database exported</source>
        <translation>Datenbank exportiert</translation>
    </message>
</context>
<context>
    <name>lodestone::app::ReportPage</name>
    <message>
        <source>Leave one out</source>
        <translation>Leave-one-out</translation>
    </message>
    <message>
        <source>Include self (paper)</source>
        <translation>Selbst einschließen (Artikel)</translation>
    </message>
    <message>
        <source>Tables IX and X: whether each test fingerprint is left out of the database it is located against</source>
        <translation>Tabellen IX und X: ob jeder Test-Fingerabdruck aus der Datenbank herausgenommen wird, gegen die er lokalisiert wird</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>every sample</source>
        <translation>jeder Messwert</translation>
    </message>
    <message>
        <source>Table XI: one route point per interval</source>
        <translation>Tabelle XI: ein Routenpunkt je Intervall</translation>
    </message>
    <message>
        <source>Update report</source>
        <translation>Bericht aktualisieren</translation>
    </message>
    <message>
        <source>Export PDF…</source>
        <translation>PDF exportieren…</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>CSV exportieren…</translation>
    </message>
    <message>
        <source>Protocol:</source>
        <translation>Protokoll:</translation>
    </message>
    <message>
        <source>σ:</source>
        <translation>σ:</translation>
    </message>
    <message>
        <source>Route points:</source>
        <translation>Routenpunkte:</translation>
    </message>
    <message>
        <source>Error CDF of:</source>
        <translation>Fehler-CDF von:</translation>
    </message>
    <message>
        <source>Evaluating %1…</source>
        <translation>%1 wird ausgewertet…</translation>
    </message>
    <message>
        <source>The project or a setting changed: press Update report.</source>
        <translation>Das Projekt oder eine Einstellung hat sich geändert: Klicken Sie auf „Bericht aktualisieren“.</translation>
    </message>
    <message numerus="yes">
        <source>Report of %n site(s)</source>
        <translation>
            <numerusform>Bericht über %n Standort</numerusform>
            <numerusform>Bericht über %n Standorte</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source> and %n route(s).</source>
        <translation>
            <numerusform> und %n Route.</numerusform>
            <numerusform> und %n Routen.</numerusform>
        </translation>
    </message>
    <message>
        <source>Wrote %1.</source>
        <translation>%1 geschrieben.</translation>
    </message>
    <message>
        <source>Wrote %1 and %2.</source>
        <translation>%1 und %2 geschrieben.</translation>
    </message>
    <message>
        <source>Export report as PDF</source>
        <translation>Bericht als PDF exportieren</translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation>PDF-Dateien (*.pdf)</translation>
    </message>
    <message>
        <source>Cannot export the report</source>
        <translation>Der Bericht kann nicht exportiert werden</translation>
    </message>
    <message>
        <source>Export report tables as CSV</source>
        <translation>Berichtstabellen als CSV exportieren</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
</context>
<context>
    <name>lodestone::app::RoutesPage</name>
    <message>
        <source>route</source>
        <translation>Route</translation>
    </message>
    <message>
        <source>fingerprint at the same position</source>
        <translation>Fingerabdruck an derselben Position</translation>
    </message>
    <message>
        <source>Distance along the route [m]</source>
        <translation>Strecke entlang der Route [m]</translation>
    </message>
    <message>
        <source>Standard deviation of the measurement model&apos;s Gaussian kernel (paper, Sec. III-A: 2 µT)</source>
        <translation>Standardabweichung des Gauß-Kerns des Messmodells (Artikel, Abschn. III-A: 2 µT)</translation>
    </message>
    <message>
        <source>Route:</source>
        <translation>Route:</translation>
    </message>
    <message>
        <source>σ:</source>
        <translation>σ:</translation>
    </message>
    <message>
        <source>Map shows:</source>
        <translation>Karte zeigt:</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#143cdc&apos;&gt;━ true route&lt;/span&gt; &amp;nbsp; &lt;span style=&apos;color:#00a028&apos;&gt;━ estimated route&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#143cdc&apos;&gt;━ wahre Route&lt;/span&gt; &amp;nbsp; &lt;span style=&apos;color:#00a028&apos;&gt;━ geschätzte Route&lt;/span&gt;</translation>
    </message>
    <message>
        <source>Component:</source>
        <translation>Komponente:</translation>
    </message>
    <message>
        <source>Route estimation (paper, Table XI)</source>
        <translation>Routenschätzung (Artikel, Tabelle XI)</translation>
    </message>
    <message>
        <source>Field along the route and in the fingerprint map (Figure 15)</source>
        <translation>Feld entlang der Route und in der Fingerabdruckkarte (Abbildung 15)</translation>
    </message>
    <message>
        <source>True and estimated route (Figure 16)</source>
        <translation>Wahre und geschätzte Route (Abbildung 16)</translation>
    </message>
    <message>
        <source>room known, %1</source>
        <translation>Raum bekannt, %1</translation>
    </message>
    <message>
        <source>global, %1</source>
        <translation>global, %1</translation>
    </message>
    <message>
        <source>%1 [%2]</source>
        <translation>%1 [%2]</translation>
    </message>
    <message>
        <source>%1 along the route</source>
        <translation>%1 entlang der Route</translation>
    </message>
    <message>
        <source>No route point lies within %1 m of a fingerprint.</source>
        <translation>Kein Routenpunkt liegt innerhalb von %1 m um einen Fingerabdruck.</translation>
    </message>
    <message>
        <source>The route has no %1 readings.</source>
        <translation>Die Route hat keine %1-Messungen.</translation>
    </message>
    <message>
        <source>Correlation of %1: r = %2. Mean over X&apos;, Y&apos;, Z&apos;: %3 (the paper: 0.93). %4 route points matched to the fingerprint within %5 m, %6 farther left out.</source>
        <translation>Korrelation von %1: r = %2. Mittel über X&apos;, Y&apos;, Z&apos;: %3 (der Artikel: 0,93). %4 Routenpunkte dem Fingerabdruck innerhalb von %5 m zugeordnet, %6 weiter entfernte ausgelassen.</translation>
    </message>
</context>
<context>
    <name>lodestone::app::SensorConnectPanel</name>
    <message>
        <source>Serial port (USB)</source>
        <translation>Serielle Schnittstelle (USB)</translation>
    </message>
    <message>
        <source>Bluetooth classic (SPP)</source>
        <translation>Bluetooth Classic (SPP)</translation>
    </message>
    <message>
        <source>Bluetooth Low Energy</source>
        <translation>Bluetooth Low Energy</translation>
    </message>
    <message>
        <source>Replay a recording</source>
        <translation>Eine Aufzeichnung wiedergeben</translation>
    </message>
    <message>
        <source>Simulator (demo house)</source>
        <translation>Simulator (Demohaus)</translation>
    </message>
    <message>
        <source>The source as lodestone-cli --source takes it; you may edit it before connecting.</source>
        <translation>Die Quelle in der Form, die lodestone-cli --source erwartet; Sie können sie vor dem Verbinden bearbeiten.</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Quelle</translation>
    </message>
    <message>
        <source>Source URI</source>
        <translation>Quell-URI</translation>
    </message>
    <message>
        <source>Choose a device first.</source>
        <translation>Wählen Sie zuerst ein Gerät.</translation>
    </message>
    <message>
        <source>Pick a listed port or type any device path, e.g. /dev/pts/3.</source>
        <translation>Wählen Sie einen aufgeführten Port oder geben Sie einen beliebigen Gerätepfad ein, z. B. /dev/pts/3.</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Port</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>Baud</translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>Scan</source>
        <translation>Suchen</translation>
    </message>
    <message>
        <source>Looks for Bluetooth devices for %1 s.</source>
        <translation>Sucht %1 s lang nach Bluetooth-Geräten.</translation>
    </message>
    <message>
        <source>devices found:</source>
        <translation>gefundene Geräte:</translation>
    </message>
    <message>
        <source>Address</source>
        <translation>Adresse</translation>
    </message>
    <message>
        <source>Nordic Thingy:52 (motion service)</source>
        <translation>Nordic Thingy:52 (Bewegungsdienst)</translation>
    </message>
    <message>
        <source>Nordic UART (text lines)</source>
        <translation>Nordic UART (Textzeilen)</translation>
    </message>
    <message>
        <source>Profile</source>
        <translation>Profil</translation>
    </message>
    <message>
        <source>a raw log or walk CSV</source>
        <translation>ein Rohprotokoll oder eine Begehungs-CSV</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>real time</source>
        <translation>Echtzeit</translation>
    </message>
    <message>
        <source>4 × faster</source>
        <translation>4 × schneller</translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation>so schnell wie möglich</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>Recordings (*.log *.csv *.txt);;All files (*)</source>
        <translation>Aufzeichnungen (*.log *.csv *.txt);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>Rate</translation>
    </message>
    <message>
        <source>Noise (σ)</source>
        <translation>Rauschen (σ)</translation>
    </message>
    <message>
        <source>A still sensor in the demo house&apos;s field.</source>
        <translation>Ein ruhender Sensor im Feld des Demohauses.</translation>
    </message>
    <message numerus="yes">
        <source>Bluetooth scan finished: %n device(s).</source>
        <translation>
            <numerusform>Bluetooth-Suche beendet: %n Gerät.</numerusform>
            <numerusform>Bluetooth-Suche beendet: %n Geräte.</numerusform>
        </translation>
    </message>
    <message>
        <source>Scanning for Bluetooth devices…</source>
        <translation>Suche nach Bluetooth-Geräten…</translation>
    </message>
    <message>
        <source>  %1 dBm</source>
        <translation>  %1 dBm</translation>
    </message>
</context>
<context>
    <name>lodestone::app::SensorDiagnosticsPanel</name>
    <message>
        <source>Static test</source>
        <translation>Statischer Test</translation>
    </message>
    <message>
        <source>Interference test</source>
        <translation>Störungstest</translation>
    </message>
    <message>
        <source>Static test done: %1 samples.</source>
        <translation>Statischer Test abgeschlossen: %1 Messwerte.</translation>
    </message>
    <message>
        <source> samples</source>
        <translation> Messwerte</translation>
    </message>
    <message>
        <source>what is tested, e.g. “desk, no hand contact”</source>
        <translation>was getestet wird, z. B. „Schreibtisch, kein Handkontakt“</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>%v / %m samples</source>
        <translation>%v / %m Messwerte</translation>
    </message>
    <message>
        <source>N:</source>
        <translation>N:</translation>
    </message>
    <message>
        <source>Hold the sensor still, away from metal and electronics, during the test.</source>
        <translation>Halten Sie den Sensor während des Tests still, fern von Metall und Elektronik.</translation>
    </message>
    <message>
        <source>Use as reference</source>
        <translation>Als Referenz verwenden</translation>
    </message>
    <message>
        <source>Compare the next run with this one (Table V: reference ÷ run × 100 %).</source>
        <translation>Den nächsten Durchlauf mit diesem vergleichen (Tabelle V: Referenz ÷ Durchlauf × 100 %).</translation>
    </message>
    <message>
        <source>Load reference…</source>
        <translation>Referenz laden…</translation>
    </message>
    <message>
        <source>Clear reference</source>
        <translation>Referenz löschen</translation>
    </message>
    <message>
        <source>Save result…</source>
        <translation>Ergebnis speichern…</translation>
    </message>
    <message>
        <source>This run is now the reference; run the test again to compare.</source>
        <translation>Dieser Durchlauf ist jetzt die Referenz; führen Sie den Test erneut aus, um zu vergleichen.</translation>
    </message>
    <message>
        <source>Load a static test</source>
        <translation>Einen statischen Test laden</translation>
    </message>
    <message>
        <source>Save the static test</source>
        <translation>Den statischen Test speichern</translation>
    </message>
    <message>
        <source>An event ends when the deviation falls below threshold − hysteresis.</source>
        <translation>Ein Ereignis endet, wenn die Abweichung unter Schwelle − Hysterese fällt.</translation>
    </message>
    <message>
        <source>vector |B − B₀|</source>
        <translation>Vektor |B − B₀|</translation>
    </message>
    <message>
        <source>total intensity |F − F₀|</source>
        <translation>Totalintensität |F − F₀|</translation>
    </message>
    <message>
        <source>Baseline</source>
        <translation>Basislinie</translation>
    </message>
    <message>
        <source>Threshold</source>
        <translation>Schwelle</translation>
    </message>
    <message>
        <source>Hysteresis</source>
        <translation>Hysterese</translation>
    </message>
    <message>
        <source>Deviation of</source>
        <translation>Abweichung von</translation>
    </message>
    <message>
        <source>Take baseline and watch</source>
        <translation>Basislinie aufnehmen und beobachten</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <source>Save report…</source>
        <translation>Bericht speichern…</translation>
    </message>
    <message>
        <source> cm/s</source>
        <translation> cm/s</translation>
    </message>
    <message>
        <source>Table VI: the object&apos;s approach speed, for the range at which it started to interfere.</source>
        <translation>Tabelle VI: die Annäherungsgeschwindigkeit des Objekts, für die Entfernung, ab der es zu stören begann.</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>When the object reached the sensor, in seconds after the baseline.</source>
        <translation>Wann das Objekt den Sensor erreichte, in Sekunden nach der Basislinie.</translation>
    </message>
    <message>
        <source>Approach</source>
        <translation>Annäherung</translation>
    </message>
    <message>
        <source>contact at</source>
        <translation>Kontakt bei</translation>
    </message>
    <message>
        <source>Save the interference report</source>
        <translation>Den Störungsbericht speichern</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>%1 gespeichert.</translation>
    </message>
    <message>
        <source>Static test running: keep the sensor still.</source>
        <translation>Statischer Test läuft: Halten Sie den Sensor still.</translation>
    </message>
    <message>
        <source>Cannot save the static test: %1</source>
        <translation>Der statische Test kann nicht gespeichert werden: %1</translation>
    </message>
    <message>
        <source>Saved the static test to %1.</source>
        <translation>Statischer Test in %1 gespeichert.</translation>
    </message>
    <message>
        <source>Cannot load the static test: %1</source>
        <translation>Der statische Test kann nicht geladen werden: %1</translation>
    </message>
    <message>
        <source>Reference loaded: %1.</source>
        <translation>Referenz geladen: %1.</translation>
    </message>
    <message>
        <source>Taking the baseline: keep objects away from the sensor.</source>
        <translation>Basislinie wird aufgenommen: Halten Sie Objekte vom Sensor fern.</translation>
    </message>
    <message>
        <source>Restart</source>
        <translation>Neu starten</translation>
    </message>
    <message>
        <source>Reference: %1 (%2 samples). Δ columns as the paper&apos;s Table V: reference ÷ this run × 100 %.</source>
        <translation>Referenz: %1 (%2 Messwerte). Δ-Spalten wie in Tabelle V des Artikels: Referenz ÷ dieser Durchlauf × 100 %.</translation>
    </message>
    <message>
        <source>No reference: use a run or load a saved one to compare two runs or two sensors.</source>
        <translation>Keine Referenz: Verwenden Sie einen Durchlauf oder laden Sie einen gespeicherten, um zwei Durchläufe oder zwei Sensoren zu vergleichen.</translation>
    </message>
    <message>
        <source>Not running</source>
        <translation>Läuft nicht</translation>
    </message>
    <message>
        <source>Take a baseline with the sensor still, then bring the object closer.</source>
        <translation>Nehmen Sie bei ruhendem Sensor eine Basislinie auf und bringen Sie dann das Objekt näher.</translation>
    </message>
    <message>
        <source>Baseline %1 %</source>
        <translation>Basislinie %1 %</translation>
    </message>
    <message>
        <source>Keep objects away from the sensor.</source>
        <translation>Halten Sie Objekte vom Sensor fern.</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Ungestört</translation>
    </message>
    <message>
        <source>Stopped (clear)</source>
        <translation>Gestoppt (ungestört)</translation>
    </message>
    <message>
        <source>Interference</source>
        <translation>Störung</translation>
    </message>
    <message>
        <source>Stopped (interference)</source>
        <translation>Gestoppt (Störung)</translation>
    </message>
    <message>
        <source>Deviation %1 %2 (max %3 %2); baseline F %4 ± %5 %2</source>
        <translation>Abweichung %1 %2 (max. %3 %2); Basislinie F %4 ± %5 %2</translation>
    </message>
    <message>
        <source>range ≈ %1 cm</source>
        <translation>Reichweite ≈ %1 cm</translation>
    </message>
    <message>
        <source>range: needs an event, a speed and a contact time</source>
        <translation>Reichweite: erfordert ein Ereignis, eine Geschwindigkeit und einen Kontaktzeitpunkt</translation>
    </message>
</context>
<context>
    <name>lodestone::app::SensorLiveView</name>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>X′, Y′, Z′ (sensor frame)</source>
        <translation>X′, Y′, Z′ (Sensorsystem)</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>field (%1)</source>
        <translation>Feld (%1)</translation>
    </message>
    <message>
        <source>F, total intensity</source>
        <translation>F, Totalintensität</translation>
    </message>
    <message>
        <source>F (%1)</source>
        <translation>F (%1)</translation>
    </message>
    <message>
        <source>Y′ against X′</source>
        <translation>Y′ gegen X′</translation>
    </message>
    <message>
        <source>X′ (%1)</source>
        <translation>X′ (%1)</translation>
    </message>
    <message>
        <source>Y′ (%1)</source>
        <translation>Y′ (%1)</translation>
    </message>
    <message>
        <source>Turn the sensor flat on the table: without a hard-iron offset the points lie on a circle around the origin.</source>
        <translation>Drehen Sie den Sensor flach auf dem Tisch: Ohne Hard-Iron-Offset liegen die Punkte auf einem Kreis um den Ursprung.</translation>
    </message>
</context>
<context>
    <name>lodestone::app::SensorPage</name>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation>Statistik</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>Live</translation>
    </message>
    <message>
        <source>Diagnostics (paper, Sec. II-A)</source>
        <translation>Diagnose (Artikel, Abschn. II-A)</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>%1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>%1 wird geöffnet…</translation>
    </message>
    <message>
        <source>Streaming from %1.</source>
        <translation>Datenstrom von %1.</translation>
    </message>
    <message>
        <source>Disconnected.</source>
        <translation>Getrennt.</translation>
    </message>
    <message>
        <source>No sensor connected</source>
        <translation>Kein Sensor verbunden</translation>
    </message>
    <message>
        <source>Streaming</source>
        <translation>Datenstrom aktiv</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>Verbindung wird hergestellt…</translation>
    </message>
    <message>
        <source>Disconnected</source>
        <translation>Getrennt</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>Opening</source>
        <translation>Wird geöffnet</translation>
    </message>
</context>
<context>
    <name>lodestone::app::SlamMapView</name>
    <message>
        <source>%1 — ATE %2 m</source>
        <translation>%1 — ATE %2 m</translation>
    </message>
    <message>
        <source>Odometry only</source>
        <translation>Nur Odometrie</translation>
    </message>
    <message>
        <source>RatSLAM experience map</source>
        <translation>RatSLAM-Erfahrungskarte</translation>
    </message>
    <message>
        <source>odometry only</source>
        <translation>nur Odometrie</translation>
    </message>
    <message>
        <source>RatSLAM path</source>
        <translation>RatSLAM-Pfad</translation>
    </message>
    <message>
        <source>link</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <source>experience</source>
        <translation>Erfahrung</translation>
    </message>
    <message>
        <source>current experience</source>
        <translation>aktuelle Erfahrung</translation>
    </message>
    <message>
        <source>ground truth (rigidly aligned)</source>
        <translation>Ground Truth (starr ausgerichtet)</translation>
    </message>
    <message>
        <source>x (m)</source>
        <translation>x (m)</translation>
    </message>
    <message>
        <source>y (m)</source>
        <translation>y (m)</translation>
    </message>
</context>
<context>
    <name>lodestone::app::SlamMatchChart</name>
    <message>
        <source>matched or new</source>
        <translation>zugeordnet oder neu</translation>
    </message>
    <message>
        <source>false match (&gt; 1 m apart)</source>
        <translation>Fehlzuordnung (&gt; 1 m entfernt)</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>false match (&gt; 1 m apart): %1</source>
        <translation>Fehlzuordnung (&gt; 1 m entfernt): %1</translation>
    </message>
    <message>
        <source>false matches: no ground truth</source>
        <translation>Fehlzuordnungen: keine Ground Truth</translation>
    </message>
</context>
<context>
    <name>lodestone::app::SlamPage</name>
    <message>
        <source>Input</source>
        <translation>Eingabe</translation>
    </message>
    <message>
        <source>What RatSLAM runs on: the simulated robot in the demo house, a walk of the current site, or a walk CSV file.</source>
        <translation>Worauf RatSLAM läuft: der simulierte Roboter im Demohaus, eine Begehung des aktuellen Standorts oder eine Begehungs-CSV-Datei.</translation>
    </message>
    <message>
        <source>Odometry</source>
        <translation>Odometrie</translation>
    </message>
    <message>
        <source>wheel v, w columns</source>
        <translation>Rad-Spalten v, w</translation>
    </message>
    <message>
        <source>pedestrian dead reckoning</source>
        <translation>Koppelnavigation für Fußgänger</translation>
    </message>
    <message>
        <source>ground truth + noise (simulated)</source>
        <translation>Ground Truth + Rauschen (simuliert)</translation>
    </message>
    <message>
        <source>Odometry of a replayed walk: its v, w columns, steps detected on its accelerometer, or simulated from its ground truth with the Kok-Solin noise and bias model (labelled as simulated in every export).</source>
        <translation>Odometrie einer wiedergegebenen Begehung: ihre Spalten v, w, auf ihrem Beschleunigungsmesser erkannte Schritte oder aus ihrer Ground Truth mit dem Rausch- und Bias-Modell von Kok-Solin simuliert (in jedem Export als simuliert gekennzeichnet).</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Ausführen</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Zurücksetzen</translation>
    </message>
    <message>
        <source>Run one step (one sample) of RatSLAM.</source>
        <translation>Einen Schritt (einen Messwert) von RatSLAM ausführen.</translation>
    </message>
    <message>
        <source>Back to step 0 with the parameters shown.</source>
        <translation>Zurück zu Schritt 0 mit den angezeigten Parametern.</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>real time</source>
        <translation>Echtzeit</translation>
    </message>
    <message>
        <source>5×</source>
        <translation>5×</translation>
    </message>
    <message>
        <source>20×</source>
        <translation>20×</translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation>so schnell wie möglich</translation>
    </message>
    <message>
        <source>Export run…</source>
        <translation>Lauf exportieren…</translation>
    </message>
    <message>
        <source>Write the experience map (JSON, CSV), trajectories, template and experience ids over time, the parameters and the summary into a folder.</source>
        <translation>Erfahrungskarte (JSON, CSV), Trajektorien, Template- und Erfahrungs-IDs über die Zeit, die Parameter und die Zusammenfassung in einen Ordner schreiben.</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Changed parameters apply at Reset.</source>
        <translation>Geänderte Parameter gelten ab dem Zurücksetzen.</translation>
    </message>
    <message>
        <source>View templates over time</source>
        <translation>Ansichts-Templates über die Zeit</translation>
    </message>
    <message>
        <source>template id</source>
        <translation>Template-ID</translation>
    </message>
    <message>
        <source>Experiences over time</source>
        <translation>Erfahrungen über die Zeit</translation>
    </message>
    <message>
        <source>experience id</source>
        <translation>Erfahrungs-ID</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <source>Pose cell activity summed over heading (x right, y up; wraps on both axes).</source>
        <translation>Aktivität der Pose-Zellen, über den Kurs summiert (x nach rechts, y nach oben; periodisch auf beiden Achsen).</translation>
    </message>
    <message>
        <source>Pose cells (x-y, summed over θ)</source>
        <translation>Pose-Zellen (x-y, über θ summiert)</translation>
    </message>
    <message>
        <source>Parameters not accepted: %1</source>
        <translation>Parameter nicht akzeptiert: %1</translation>
    </message>
    <message>
        <source>Demo robot: 4 laps of the house</source>
        <translation>Demoroboter: 4 Runden durch das Haus</translation>
    </message>
    <message>
        <source>Demo robot, paper %1</source>
        <translation>Demoroboter, Artikel %1</translation>
    </message>
    <message>
        <source>Walk: %1</source>
        <translation>Begehung: %1</translation>
    </message>
    <message>
        <source>Walk CSV file…</source>
        <translation>Begehungs-CSV-Datei…</translation>
    </message>
    <message>
        <source>Live sensor (unavailable)</source>
        <translation>Live-Sensor (nicht verfügbar)</translation>
    </message>
    <message>
        <source>Open walk CSV</source>
        <translation>Begehungs-CSV öffnen</translation>
    </message>
    <message>
        <source>Walk CSV (*.csv)</source>
        <translation>Begehungs-CSV (*.csv)</translation>
    </message>
    <message>
        <source>4 laps through the house</source>
        <translation>4 Runden durch das Haus</translation>
    </message>
    <message>
        <source>Demo robot: %1 at 0.5 m/s, 5 Hz; wheel odometry with noise and a gyro that over-reads turns by 5 %. Ground truth known.</source>
        <translation>Demoroboter: %1 mit 0,5 m/s, 5 Hz; Radodometrie mit Rauschen und einem Gyroskop, das Drehungen um 5 % überschätzt. Ground Truth bekannt.</translation>
    </message>
    <message>
        <source>%1: %2 samples, odometry %3%4</source>
        <translation>%1: %2 Messwerte, Odometrie %3%4</translation>
    </message>
    <message>
        <source>Walk CSV: %1 (choose again to open another)</source>
        <translation>Begehungs-CSV: %1 (erneut wählen, um eine andere zu öffnen)</translation>
    </message>
    <message>
        <source>Exported the run (map, trajectories, matches, parameters, summary) to %1</source>
        <translation>Lauf (Karte, Trajektorien, Zuordnungen, Parameter, Zusammenfassung) nach %1 exportiert</translation>
    </message>
    <message>
        <source>Export RatSLAM run to folder</source>
        <translation>RatSLAM-Lauf in Ordner exportieren</translation>
    </message>
    <message>
        <source>Restart</source>
        <translation>Neu starten</translation>
    </message>
    <message>
        <source>step %1 of %2
templates %3
experiences %4
links %5
loop closures %6</source>
        <translation>Schritt %1 von %2
Templates %3
Erfahrungen %4
Verbindungen %5
Schleifenschlüsse %6</translation>
    </message>
    <message>
        <source>
false matches %1 %
ATE odometry %2 m
ATE RatSLAM %3 m</source>
        <translation>
Fehlzuordnungen %1 %
ATE Odometrie %2 m
ATE RatSLAM %3 m</translation>
    </message>
    <message>
        <source>
no ground truth:
no trajectory error</source>
        <translation>
keine Ground Truth:
kein Trajektorienfehler</translation>
    </message>
    <message>
        <source>
%1 steps moved &gt; 1 cell</source>
        <translation>
%1 Schritte um &gt; 1 Zelle bewegt</translation>
    </message>
</context>
<context>
    <name>lodestone::app::SlamParamsPanel</name>
    <message>
        <source>&lt;b&gt;Table XII&lt;/b&gt; (paper defaults)</source>
        <translation>&lt;b&gt;Tabelle XII&lt;/b&gt; (Standardwerte des Artikels)</translation>
    </message>
    <message>
        <source>Match threshold</source>
        <translation>Zuordnungsschwelle</translation>
    </message>
    <message>
        <source>Local view: a new view template is made when the best match weight (product of Gaussian kernels over the field components) is below this. Paper: 0.5.</source>
        <translation>Lokale Ansicht: Ein neues Ansichts-Template wird angelegt, wenn das beste Zuordnungsgewicht (Produkt der Gauß-Kerne über die Feldkomponenten) darunter liegt. Artikel: 0,5.</translation>
    </message>
    <message>
        <source>Recency (samples)</source>
        <translation>Aktualität (Messwerte)</translation>
    </message>
    <message>
        <source>Templates created within this many samples are not match candidates, so the reading just taken does not match itself (40 samples = 8 s at 5 Hz). Paper: 40.</source>
        <translation>Templates, die innerhalb so vieler Messwerte angelegt wurden, sind keine Zuordnungskandidaten, damit die gerade aufgenommene Messung nicht sich selbst zugeordnet wird (40 Messwerte = 8 s bei 5 Hz). Artikel: 40.</translation>
    </message>
    <message>
        <source>Pose cells x-y</source>
        <translation>Pose-Zellen x-y</translation>
    </message>
    <message>
        <source>Number of pose cells along x and along y; the network wraps, so the space covered is this times the cell size. Paper: 37.</source>
        <translation>Anzahl der Pose-Zellen entlang x und entlang y; das Netz ist periodisch, daher ist der abgedeckte Raum dieser Wert mal die Zellengröße. Artikel: 37.</translation>
    </message>
    <message>
        <source>Injection energy</source>
        <translation>Injektionsenergie</translation>
    </message>
    <message>
        <source>Energy a matched view template injects at the pose cells it was remembered with; larger values snap the packet faster but also to false matches. Paper: 0.03.</source>
        <translation>Energie, die ein zugeordnetes Ansichts-Template in die Pose-Zellen einspeist, mit denen es gespeichert wurde; größere Werte ziehen das Paket schneller heran, aber auch zu Fehlzuordnungen. Artikel: 0,03.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Local view&lt;/b&gt;</source>
        <translation>&lt;b&gt;Lokale Ansicht&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Kernel sigma (µT)</source>
        <translation>Kern-Sigma (µT)</translation>
    </message>
    <message>
        <source>Standard deviation of the Gaussian kernel comparing a reading with a template, per component. Paper: 0.67 µT.</source>
        <translation>Standardabweichung des Gauß-Kerns, der eine Messung mit einem Template vergleicht, je Komponente. Artikel: 0,67 µT.</translation>
    </message>
    <message>
        <source>X&apos;, Y&apos;, Z&apos; (paper)</source>
        <translation>X&apos;, Y&apos;, Z&apos; (Artikel)</translation>
    </message>
    <message>
        <source>H, Z (heading-invariant)</source>
        <translation>H, Z (kursunabhängig)</translation>
    </message>
    <message>
        <source>F, H, Z (heading-invariant)</source>
        <translation>F, H, Z (kursunabhängig)</translation>
    </message>
    <message>
        <source>F only</source>
        <translation>Nur F</translation>
    </message>
    <message>
        <source>What a template holds: the sensor-frame components of the paper&apos;s eq. (7), or the tilt-compensated horizontal and vertical intensities, which do not change with the device&apos;s heading (hand-held devices).</source>
        <translation>Was ein Template enthält: die Komponenten im Sensorsystem aus Gl. (7) des Artikels oder die neigungskompensierten Horizontal- und Vertikalintensitäten, die sich mit dem Kurs des Geräts nicht ändern (Handgeräte).</translation>
    </message>
    <message>
        <source>Components</source>
        <translation>Komponenten</translation>
    </message>
    <message>
        <source>Sequence length</source>
        <translation>Sequenzlänge</translation>
    </message>
    <message>
        <source>Readings per template, resampled by distance travelled (1 = a single reading, the paper). Longer sequences are more distinctive.</source>
        <translation>Messungen je Template, nach zurückgelegter Strecke neu abgetastet (1 = eine einzelne Messung, wie im Artikel). Längere Sequenzen sind unterscheidbarer.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Pose cells and experience map&lt;/b&gt;</source>
        <translation>&lt;b&gt;Pose-Zellen und Erfahrungskarte&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Cell size (m)</source>
        <translation>Zellengröße (m)</translation>
    </message>
    <message>
        <source>Metres per pose cell in x and y; one step should move the packet at most one cell.</source>
        <translation>Meter je Pose-Zelle in x und y; ein Schritt sollte das Paket höchstens um eine Zelle bewegen.</translation>
    </message>
    <message>
        <source>Pose cells θ</source>
        <translation>Pose-Zellen θ</translation>
    </message>
    <message>
        <source>Number of heading cells (36 = 10° each, RatSLAM default).</source>
        <translation>Anzahl der Kurszellen (36 = je 10°, RatSLAM-Standard).</translation>
    </message>
    <message>
        <source>Experience threshold (cells)</source>
        <translation>Erfahrungsschwelle (Zellen)</translation>
    </message>
    <message>
        <source>A new experience when the pose-cell estimate moves further than this from the current experience (x, y and θ cells combined). RatSLAM default: 2.</source>
        <translation>Eine neue Erfahrung, wenn sich die Pose-Zellen-Schätzung weiter als dieser Wert von der aktuellen Erfahrung entfernt (x-, y- und θ-Zellen zusammen). RatSLAM-Standard: 2.</translation>
    </message>
    <message>
        <source>Map correction</source>
        <translation>Kartenkorrektur</translation>
    </message>
    <message>
        <source>Share of each link&apos;s error corrected per relaxation pass of the experience map. RatSLAM default: 0.5.</source>
        <translation>Anteil des Fehlers jeder Verbindung, der pro Relaxationsdurchgang der Erfahrungskarte korrigiert wird. RatSLAM-Standard: 0,5.</translation>
    </message>
    <message>
        <source>Relaxation passes</source>
        <translation>Relaxationsdurchgänge</translation>
    </message>
    <message>
        <source>Relaxation passes over all links after every change of the map. RatSLAM default: 10.</source>
        <translation>Relaxationsdurchgänge über alle Verbindungen nach jeder Änderung der Karte. RatSLAM-Standard: 10.</translation>
    </message>
</context>
<context>
    <name>lodestone::app::StatisticsPage</name>
    <message>
        <source>Field variation and coverage per site (paper, Tables VII–VIII)</source>
        <translation>Feldvariation und Abdeckung je Standort (Artikel, Tabellen VII–VIII)</translation>
    </message>
    <message>
        <source>σ is the standard deviation of a component over all fingerprints of the site: the larger it is, the more the field changes from cell to cell and the easier cells are to tell apart. The paper measured σ X′/Y′/Z′ of 5.70/4.63/5.11 µT in a house, 5.49/5.52/4.65 in an apartment and 6.99/4.84/8.08 in a lab (Table VII), against 1.45/1.28/0.55 in a garden and 3.53/3.30/2.65 in a street (Table VIII).</source>
        <translation>σ ist die Standardabweichung einer Komponente über alle Fingerabdrücke des Standorts: Je größer sie ist, desto stärker ändert sich das Feld von Zelle zu Zelle und desto leichter lassen sich Zellen unterscheiden. Der Artikel maß σ X′/Y′/Z′ von 5,70/4,63/5,11 µT in einem Haus, 5,49/5,52/4,65 in einer Wohnung und 6,99/4,84/8,08 in einem Labor (Tabelle VII), gegenüber 1,45/1,28/0,55 in einem Garten und 3,53/3,30/2,65 in einer Straße (Tabelle VIII).</translation>
    </message>
</context>
<context>
    <name>lodestone::app::SurveyPage</name>
    <message>
        <source>%v / %m samples, %1 s left</source>
        <translation>%v / %m Messwerte, noch %1 s</translation>
    </message>
    <message>
        <source>%v / %m samples</source>
        <translation>%v / %m Messwerte</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Use the simulated sensor</source>
        <translation>Simulierten Sensor verwenden</translation>
    </message>
    <message>
        <source>A sensor without hardware in the demo building&apos;s field; it moves to each cell you capture.</source>
        <translation>Ein Sensor ohne Hardware im Feld des Demogebäudes; er bewegt sich zu jeder Zelle, die Sie erfassen.</translation>
    </message>
    <message>
        <source>Survey progress</source>
        <translation>Vermessungsfortschritt</translation>
    </message>
    <message>
        <source>Re-capture</source>
        <translation>Erneut erfassen</translation>
    </message>
    <message>
        <source>Keep</source>
        <translation>Behalten</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <source>Undone: %1</source>
        <translation>Rückgängig gemacht: %1</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>Redone: %1</source>
        <translation>Wiederholt: %1</translation>
    </message>
    <message>
        <source>A capture is running: wait for it or cancel it first.</source>
        <translation>Eine Erfassung läuft: Warten Sie, bis sie fertig ist, oder brechen Sie sie zuerst ab.</translation>
    </message>
    <message>
        <source>No sensor. Connect one on the Sensor page, or use the simulated sensor.</source>
        <translation>Kein Sensor. Verbinden Sie einen auf der Seite „Sensor“ oder verwenden Sie den simulierten Sensor.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>No captures yet</source>
        <translation>Noch keine Erfassungen</translation>
    </message>
    <message>
        <source>Not yet on disk: the first capture creates an autosave file.</source>
        <translation>Noch nicht auf der Festplatte: Die erste Erfassung legt eine automatische Sicherungsdatei an.</translation>
    </message>
    <message>
        <source>Every cell is saved as it completes, to the autosave file %1. Use File → Save As to name it.</source>
        <translation>Jede Zelle wird nach Abschluss in der automatischen Sicherungsdatei %1 gespeichert. Benennen Sie sie mit Datei → Speichern unter.</translation>
    </message>
    <message>
        <source>Every cell is saved to %1 as it completes.</source>
        <translation>Jede Zelle wird nach Abschluss in %1 gespeichert.</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>Erfassen</translation>
    </message>
    <message>
        <source> samples</source>
        <translation> Messwerte</translation>
    </message>
    <message>
        <source>Samples averaged per cell (the paper uses 200).</source>
        <translation>Gemittelte Messwerte je Zelle (der Artikel verwendet 200).</translation>
    </message>
    <message>
        <source>Per cell:</source>
        <translation>Je Zelle:</translation>
    </message>
    <message>
        <source> µT</source>
        <translation> µT</translation>
    </message>
    <message>
        <source>A capture whose standard deviation exceeds this on any component is flagged as unstable.</source>
        <translation>Eine Erfassung, deren Standardabweichung bei einer Komponente diesen Wert überschreitet, wird als instabil markiert.</translation>
    </message>
    <message>
        <source>Stability limit (sd):</source>
        <translation>Stabilitätsgrenze (SD):</translation>
    </message>
    <message>
        <source>Hold the sensor still</source>
        <translation>Sensor stillhalten</translation>
    </message>
    <message>
        <source>Cancel capture</source>
        <translation>Erfassung abbrechen</translation>
    </message>
    <message>
        <source>Click an empty cell on the plan to capture it; click a captured one to select it.</source>
        <translation>Klicken Sie auf eine leere Zelle im Plan, um sie zu erfassen; klicken Sie auf eine erfasste, um sie auszuwählen.</translation>
    </message>
    <message>
        <source>Selected cell</source>
        <translation>Ausgewählte Zelle</translation>
    </message>
    <message>
        <source>Note for this cell (e.g. “next to the radiator”)</source>
        <translation>Notiz zu dieser Zelle (z. B. „neben dem Heizkörper“)</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>No cell selected.</source>
        <translation>Keine Zelle ausgewählt.</translation>
    </message>
    <message>
        <source>Cell at (%1, %2) m</source>
        <translation>Zelle bei (%1, %2) m</translation>
    </message>
    <message>
        <source>
F %1 µT (sd %2)
X&apos; %3, Y&apos; %4, Z&apos; %5 µT
%6 samples, largest sd %7 µT%8
%9, %10</source>
        <translation>
F %1 µT (SD %2)
X&apos; %3, Y&apos; %4, Z&apos; %5 µT
%6 Messwerte, größte SD %7 µT%8
%9, %10</translation>
    </message>
    <message>
        <source> — unstable</source>
        <translation> — instabil</translation>
    </message>
    <message>
        <source>
Capturing…</source>
        <translation>
Erfassung läuft…</translation>
    </message>
    <message>
        <source>
Not captured yet.</source>
        <translation>
Noch nicht erfasst.</translation>
    </message>
    <message>
        <source>Walk mode</source>
        <translation>Begehungsmodus</translation>
    </message>
    <message>
        <source>Start walk</source>
        <translation>Begehung starten</translation>
    </message>
    <message>
        <source>Finish</source>
        <translation>Fertigstellen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Bin walks into cells</source>
        <translation>Begehungen in Zellen zusammenfassen</translation>
    </message>
    <message>
        <source>Average the walks&apos; samples per grid cell into fingerprints for the cells not captured yet.</source>
        <translation>Die Messwerte der Begehungen je Rasterzelle zu Fingerabdrücken für die noch nicht erfassten Zellen mitteln.</translation>
    </message>
    <message>
        <source>Recording: %1 samples, %2 waypoints. Click the plan where you are as you pass landmarks.</source>
        <translation>Aufzeichnung: %1 Messwerte, %2 Wegpunkte. Klicken Sie beim Passieren von Orientierungspunkten auf Ihre Position im Plan.</translation>
    </message>
    <message numerus="yes">
        <source>%n walk(s) stored for this site.</source>
        <translation>
            <numerusform>%n Begehung für diesen Standort gespeichert.</numerusform>
            <numerusform>%n Begehungen für diesen Standort gespeichert.</numerusform>
        </translation>
    </message>
    <message>
        <source>Map confidence</source>
        <translation>Kartenvertrauen</translation>
    </message>
    <message>
        <source>From the Gaussian-process map of F: the share of the walkable cells where the map&apos;s
predicted sd is at or below the target, and the cells that would help it most.</source>
        <translation>Aus der Gauß-Prozess-Karte von F: der Anteil begehbarer Zellen, in denen die vorhergesagte SD
der Karte höchstens dem Ziel entspricht, und die Zellen, die ihr am meisten helfen würden.</translation>
    </message>
    <message>
        <source>How well the map must know the field (predicted sd) for a cell to count as known</source>
        <translation>Wie genau die Karte das Feld kennen muss (vorhergesagte SD), damit eine Zelle als bekannt gilt</translation>
    </message>
    <message>
        <source>Show next cells</source>
        <translation>Nächste Zellen zeigen</translation>
    </message>
    <message>
        <source>Ring the cells where a capture would reduce the map&apos;s uncertainty most,
numbered best first and at least 1 m apart; follow them or not</source>
        <translation>Die Zellen einkreisen, in denen eine Messung die Unsicherheit der Karte am stärksten senkt,
beste zuerst nummeriert und mindestens 1 m voneinander entfernt; ihnen folgen oder nicht</translation>
    </message>
    <message>
        <source>Target sd:</source>
        <translation>Ziel-SD:</translation>
    </message>
    <message>
        <source>%1 (x %2, y %3 m)</source>
        <translation>%1 (x %2, y %3 m)</translation>
    </message>
    <message>
        <source>cell</source>
        <translation>Zelle</translation>
    </message>
    <message>
        <source>%1. %2, sd %3 %4</source>
        <translation>%1. %2, SD %3 %4</translation>
    </message>
    <message>
        <source>%1. %2</source>
        <translation>%1. %2</translation>
    </message>
    <message>
        <source>Next cells to measure:
%1</source>
        <translation>Als Nächstes zu messende Zellen:
%1</translation>
    </message>
</context>
<context>
    <name>lodestone::core</name>
    <message>
        <source>gaps %1 % &gt;= %2 %</source>
        <translation>Lücken %1 % &gt;= %2 %</translation>
    </message>
    <message>
        <source>variance %1 % &gt;= %2 %</source>
        <translation>Varianz %1 % &gt;= %2 %</translation>
    </message>
    <message>
        <source>wobble %1 % &gt;= %2 %</source>
        <translation>Taumeln %1 % &gt;= %2 %</translation>
    </message>
    <message>
        <source>fit error %1 % &gt;= %2 %</source>
        <translation>Anpassungsfehler %1 % &gt;= %2 %</translation>
    </message>
    <message>
        <source>field %1 uT outside the accepted geomagnetic range</source>
        <translation>Feld %1 µT außerhalb des zulässigen geomagnetischen Bereichs</translation>
    </message>
    <message>
        <source>field %1 uT is %2 % from the expected %3 uT</source>
        <translation>Feld %1 µT weicht %2 % von den erwarteten %3 µT ab</translation>
    </message>
    <message>
        <source>requested: circle fit in the %1 plane (rotation about %2&apos;)</source>
        <translation>angefordert: Kreisanpassung in der %1-Ebene (Drehung um %2&apos;)</translation>
    </message>
    <message>
        <source>requested: %1 (%2-parameter fit)</source>
        <translation>angefordert: %1 (Anpassung mit %2 Parametern)</translation>
    </message>
    <message>
        <source>auto: the samples lie in a plane (thickness %1 &lt; %2): a planar rotation about %3&apos;, circle fit in the %4 plane; the %3&apos; offset is not observable</source>
        <translation>auto: die Messwerte liegen in einer Ebene (Dicke %1 &lt; %2): ebene Drehung um %3&apos;, Kreisanpassung in der %4-Ebene; der %3&apos;-Offset ist nicht beobachtbar</translation>
    </message>
    <message>
        <source>auto: sphere (hard iron only)</source>
        <translation>auto: Kugel (nur Hard-Iron)</translation>
    </message>
    <message>
        <source>auto: %1: fit error %2 % against %3 % for the %4 (%5 samples, gaps %6 %)</source>
        <translation>auto: %1: Anpassungsfehler %2 % gegenüber %3 % für %4 (%5 Messwerte, Lücken %6 %)</translation>
    </message>
    <message>
        <source>auto: sphere (hard iron only); the ellipsoids did not improve the fit by the margin</source>
        <translation>auto: Kugel (nur Hard-Iron); die Ellipsoide haben die Anpassung nicht ausreichend verbessert</translation>
    </message>
    <message>
        <source>auto: sphere (hard iron only); %1</source>
        <translation>auto: Kugel (nur Hard-Iron); %1</translation>
    </message>
    <message>
        <source>the database has no rooms</source>
        <translation>die Datenbank hat keine Räume</translation>
    </message>
</context>
<context>
    <name>lodestone::models</name>
    <message>
        <source>the device is held at the survey&apos;s orientation</source>
        <translation>das Gerät wird in der Ausrichtung der Vermessung gehalten</translation>
    </message>
    <message>
        <source>Orientation fixed: %1, so the sensor axes point as they did during the survey.</source>
        <translation>Ausrichtung fest: %1, sodass die Sensorachsen wie bei der Vermessung zeigen.</translation>
    </message>
    <message>
        <source>Waiting for the first sample to show whether the sensor reports gravity.</source>
        <translation>Warte auf den ersten Messwert, um zu sehen, ob der Sensor die Schwerkraft meldet.</translation>
    </message>
    <message>
        <source>The sensor reports gravity, so the tilt-compensated horizontal and vertical components do not depend on how it is held.</source>
        <translation>Der Sensor meldet die Schwerkraft, daher hängen die neigungskompensierten Horizontal- und Vertikalkomponenten nicht davon ab, wie er gehalten wird.</translation>
    </message>
    <message>
        <source>The sensor reports gravity, but the database was surveyed without it (it has no tilt-compensated H, Z), so only the total intensity is comparable.</source>
        <translation>Der Sensor meldet die Schwerkraft, aber die Datenbank wurde ohne sie vermessen (sie hat kein neigungskompensiertes H, Z), daher ist nur die Totalintensität vergleichbar.</translation>
    </message>
    <message>
        <source>The sensor reports no gravity, and only the total intensity does not depend on the device&apos;s orientation.</source>
        <translation>Der Sensor meldet keine Schwerkraft, und nur die Totalintensität hängt nicht von der Ausrichtung des Geräts ab.</translation>
    </message>
    <message>
        <source>total intensity |B|, independent of how the device is held</source>
        <translation>Totalintensität |B|, unabhängig davon, wie das Gerät gehalten wird</translation>
    </message>
    <message>
        <source>sensor x axis (depends on heading)</source>
        <translation>Sensor-x-Achse (abhängig vom Kurs)</translation>
    </message>
    <message>
        <source>sensor y axis (depends on heading)</source>
        <translation>Sensor-y-Achse (abhängig vom Kurs)</translation>
    </message>
    <message>
        <source>sensor z axis (vertical when the device is held level)</source>
        <translation>Sensor-z-Achse (senkrecht, wenn das Gerät waagerecht gehalten wird)</translation>
    </message>
    <message>
        <source>sensor-frame horizontal sqrt(X&apos;² + Y&apos;²), heading-invariant when level</source>
        <translation>Horizontalkomponente im Sensorsystem sqrt(X&apos;² + Y&apos;²), kursunabhängig bei waagerechter Haltung</translation>
    </message>
    <message>
        <source>tilt-compensated vertical component (needs gravity)</source>
        <translation>neigungskompensierte Vertikalkomponente (erfordert Schwerkraft)</translation>
    </message>
    <message>
        <source>tilt-compensated horizontal component (needs gravity)</source>
        <translation>neigungskompensierte Horizontalkomponente (erfordert Schwerkraft)</translation>
    </message>
    <message>
        <source>The walk &apos;%1&apos; has fewer than two samples.</source>
        <translation>Die Begehung „%1“ hat weniger als zwei Messwerte.</translation>
    </message>
    <message>
        <source>Odometry from ground truth needs a position for every sample; &apos;%1&apos; has none or a gap.</source>
        <translation>Odometrie aus der Ground Truth erfordert eine Position für jeden Messwert; „%1“ hat keine oder eine Lücke.</translation>
    </message>
    <message>
        <source>Wheel odometry reads the v and w columns of a walk CSV; open the walk from its CSV file.</source>
        <translation>Radodometrie liest die Spalten v und w einer Begehungs-CSV; öffnen Sie die Begehung aus ihrer CSV-Datei.</translation>
    </message>
    <message>
        <source>No odometry for &apos;%1&apos;: %2</source>
        <translation>Keine Odometrie für „%1“: %2</translation>
    </message>
    <message>
        <source>Cannot read the walk %1: %2</source>
        <translation>Die Begehung %1 kann nicht gelesen werden: %2</translation>
    </message>
</context>
<context>
    <name>lodestone::models::CalibrationStore</name>
    <message>
        <source>The calibration could not be stored in the project.</source>
        <translation>Die Kalibrierung konnte nicht im Projekt gespeichert werden.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::CalibrationUploader</name>
    <message>
        <source>This sensor does not report its calibration back (it is no MotionCal-firmware device), so a calibration sent to it could not be confirmed.</source>
        <translation>Dieser Sensor meldet seine Kalibrierung nicht zurück (er ist kein Gerät mit MotionCal-Firmware), daher konnte eine an ihn gesendete Kalibrierung nicht bestätigt werden.</translation>
    </message>
    <message>
        <source>The calibration cannot be sent: %1</source>
        <translation>Die Kalibrierung kann nicht gesendet werden: %1</translation>
    </message>
    <message>
        <source>The calibration could not be written to %1 (is it connected?).</source>
        <translation>Die Kalibrierung konnte nicht nach %1 geschrieben werden (ist es verbunden?).</translation>
    </message>
    <message>
        <source>Sent %1 bytes; waiting for the device to echo its new calibration…</source>
        <translation>%1 Byte gesendet; warte darauf, dass das Gerät seine neue Kalibrierung zurückmeldet…</translation>
    </message>
    <message>
        <source>Sending cancelled.</source>
        <translation>Senden abgebrochen.</translation>
    </message>
    <message>
        <source>The device confirmed the calibration (its Cal1 and Cal2 echo match what was sent).</source>
        <translation>Das Gerät hat die Kalibrierung bestätigt (seine Rückmeldung von Cal1 und Cal2 stimmt mit dem Gesendeten überein).</translation>
    </message>
    <message>
        <source>offsets (Cal1)</source>
        <translation>Offsets (Cal1)</translation>
    </message>
    <message>
        <source> and </source>
        <translation> und </translation>
    </message>
    <message>
        <source>soft-iron matrix (Cal2)</source>
        <translation>Soft-Iron-Matrix (Cal2)</translation>
    </message>
    <message>
        <source>The device echoed a different calibration: its %1 do not match what was sent. The device may not have stored it; send again.</source>
        <translation>Das Gerät hat eine andere Kalibrierung zurückgemeldet: Seine %1 stimmen nicht mit dem Gesendeten überein. Das Gerät hat sie möglicherweise nicht gespeichert; senden Sie erneut.</translation>
    </message>
    <message>
        <source>No calibration echo from the device within %1 s; it may not have stored the calibration.</source>
        <translation>Keine Kalibrierungsrückmeldung vom Gerät innerhalb von %1 s; es hat die Kalibrierung möglicherweise nicht gespeichert.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::CalibrationWizard</name>
    <message>
        <source>The sensor changed, so the calibration was restarted.</source>
        <translation>Der Sensor hat gewechselt, daher wurde die Kalibrierung neu gestartet.</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Live check</source>
        <translation>Live-Prüfung</translation>
    </message>
    <message>
        <source>Rotate</source>
        <translation>Drehen</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Prüfen</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Speichern</translation>
    </message>
    <message>
        <source>Waiting for samples from the sensor…</source>
        <translation>Warte auf Messwerte vom Sensor…</translation>
    </message>
    <message>
        <source>Uncalibrated |B| = %1 µT, within the Earth&apos;s field range (%2–%3 µT).</source>
        <translation>Unkalibriertes |B| = %1 µT, innerhalb des Bereichs des Erdfelds (%2–%3 µT).</translation>
    </message>
    <message>
        <source>Uncalibrated |B| = %1 µT is outside the Earth&apos;s field range (%2–%3 µT): check the sensor&apos;s unit and scale, and keep it away from magnets, steel and electronics.</source>
        <translation>Unkalibriertes |B| = %1 µT liegt außerhalb des Bereichs des Erdfelds (%2–%3 µT): Prüfen Sie Einheit und Skalierung des Sensors und halten Sie ihn von Magneten, Stahl und Elektronik fern.</translation>
    </message>
    <message>
        <source>Connect a sensor on the Sensor page first.</source>
        <translation>Verbinden Sie zuerst einen Sensor auf der Seite „Sensor“.</translation>
    </message>
    <message>
        <source>No calibration can be made from these samples yet: %1</source>
        <translation>Aus diesen Messwerten lässt sich noch keine Kalibrierung berechnen: %1</translation>
    </message>
    <message>
        <source>the metrics have not yet been good together</source>
        <translation>die Kennwerte waren noch nicht gleichzeitig gut</translation>
    </message>
    <message>
        <source>This calibration is not acceptable yet: %1.</source>
        <translation>Diese Kalibrierung ist noch nicht akzeptabel: %1.</translation>
    </message>
    <message>
        <source>; </source>
        <translation>; </translation>
    </message>
    <message>
        <source>There is no calibration to save.</source>
        <translation>Es gibt keine Kalibrierung zum Speichern.</translation>
    </message>
    <message>
        <source>Only an acceptable calibration can be sent to the device.</source>
        <translation>Nur eine akzeptable Kalibrierung kann an das Gerät gesendet werden.</translation>
    </message>
    <message>
        <source>Press Start to read the sensor&apos;s field.</source>
        <translation>Klicken Sie auf „Start“, um das Feld des Sensors zu lesen.</translation>
    </message>
    <message>
        <source>Connect a sensor on the Sensor page, then press Start.</source>
        <translation>Verbinden Sie einen Sensor auf der Seite „Sensor“ und klicken Sie dann auf „Start“.</translation>
    </message>
    <message>
        <source>Hold the sensor still while its field is read.</source>
        <translation>Halten Sie den Sensor still, während sein Feld gelesen wird.</translation>
    </message>
    <message>
        <source>The field reads well. Press Rotate and turn the sensor slowly through every orientation.</source>
        <translation>Das Feld wird gut gelesen. Klicken Sie auf „Drehen“ und drehen Sie den Sensor langsam durch alle Ausrichtungen.</translation>
    </message>
    <message>
        <source>Enough samples: press Review.</source>
        <translation>Genug Messwerte: Klicken Sie auf „Prüfen“.</translation>
    </message>
    <message>
        <source>Coverage and fit are good: press Review.</source>
        <translation>Abdeckung und Anpassung sind gut: Klicken Sie auf „Prüfen“.</translation>
    </message>
    <message>
        <source>Too fast: hold still a moment, then turn the sensor slowly and smoothly.</source>
        <translation>Zu schnell: Kurz stillhalten, dann den Sensor langsam und gleichmäßig drehen.</translation>
    </message>
    <message>
        <source>Rotate the sensor: tumble it slowly through every orientation (or one full turn flat on a table).</source>
        <translation>Drehen Sie den Sensor: Wenden Sie ihn langsam durch alle Ausrichtungen (oder eine volle Drehung flach auf einem Tisch).</translation>
    </message>
    <message>
        <source>Keep rotating: %1 of %2 regions still empty.</source>
        <translation>Weiter drehen: %1 von %2 Bereichen noch leer.</translation>
    </message>
    <message>
        <source>Keep rotating: %1 samples so far.</source>
        <translation>Weiter drehen: bisher %1 Messwerte.</translation>
    </message>
    <message>
        <source>Check the circles, then Save.</source>
        <translation>Prüfen Sie die Kreise und klicken Sie dann auf „Speichern“.</translation>
    </message>
    <message>
        <source>Not acceptable yet: go back and rotate more.</source>
        <translation>Noch nicht akzeptabel: Gehen Sie zurück und drehen Sie weiter.</translation>
    </message>
    <message>
        <source>Saved. Later samples of this sensor are corrected.</source>
        <translation>Gespeichert. Spätere Messwerte dieses Sensors werden korrigiert.</translation>
    </message>
    <message>
        <source>Gaps</source>
        <translation>Lücken</translation>
    </message>
    <message>
        <source>Variance</source>
        <translation>Varianz</translation>
    </message>
    <message>
        <source>Wobble</source>
        <translation>Taumeln</translation>
    </message>
    <message>
        <source>Fit error</source>
        <translation>Anpassungsfehler</translation>
    </message>
</context>
<context>
    <name>lodestone::models::CaptureSession</name>
    <message>
        <source>The sensor stopped sending samples.</source>
        <translation>Der Sensor sendet keine Messwerte mehr.</translation>
    </message>
    <message>
        <source>The sensor was replaced.</source>
        <translation>Der Sensor wurde ersetzt.</translation>
    </message>
    <message>
        <source>A capture is already running.</source>
        <translation>Es läuft bereits eine Erfassung.</translation>
    </message>
    <message>
        <source>No sensor is streaming: connect one on the Sensor page.</source>
        <translation>Kein Sensor liefert Daten: Verbinden Sie einen auf der Seite „Sensor“.</translation>
    </message>
    <message>
        <source>A capture needs at least one sample.</source>
        <translation>Eine Erfassung erfordert mindestens einen Messwert.</translation>
    </message>
    <message>
        <source>The sensor reported an error.</source>
        <translation>Der Sensor hat einen Fehler gemeldet.</translation>
    </message>
    <message>
        <source>The sensor disconnected.</source>
        <translation>Die Verbindung zum Sensor wurde getrennt.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::DiagnosticsInterferenceModel</name>
    <message>
        <source>The sensor was changed; the interference test stopped.</source>
        <translation>Der Sensor wurde gewechselt; der Störungstest wurde beendet.</translation>
    </message>
    <message>
        <source>ongoing</source>
        <translation>laufend</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Start (s)</source>
        <translation>Beginn (s)</translation>
    </message>
    <message>
        <source>End (s)</source>
        <translation>Ende (s)</translation>
    </message>
    <message>
        <source>Duration (s)</source>
        <translation>Dauer (s)</translation>
    </message>
    <message>
        <source>Peak deviation (%1)</source>
        <translation>Maximale Abweichung (%1)</translation>
    </message>
    <message>
        <source>ΔF at peak (%1)</source>
        <translation>ΔF am Maximum (%1)</translation>
    </message>
    <message>
        <source>Invalid interference test settings: %1.</source>
        <translation>Ungültige Einstellungen für den Störungstest: %1.</translation>
    </message>
    <message>
        <source>Connect a sensor first: the interference test reads the streaming sensor.</source>
        <translation>Verbinden Sie zuerst einen Sensor: Der Störungstest liest den aktiven Sensor.</translation>
    </message>
    <message>
        <source>There is no interference test to save yet.</source>
        <translation>Es gibt noch keinen Störungstest zum Speichern.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::DiagnosticsStaticTestModel</name>
    <message>
        <source>The sensor was changed during the static test; the test was stopped after %1 samples.</source>
        <translation>Der Sensor wurde während des statischen Tests gewechselt; der Test wurde nach %1 Messwerten beendet.</translation>
    </message>
    <message>
        <source>The sensor failed during the static test; the test was stopped after %1 samples.</source>
        <translation>Der Sensor ist während des statischen Tests ausgefallen; der Test wurde nach %1 Messwerten beendet.</translation>
    </message>
    <message>
        <source>%1 standard errors: above about 3 the shift is more than sensor noise.</source>
        <translation>%1 Standardfehler: Über etwa 3 ist die Verschiebung größer als das Sensorrauschen.</translation>
    </message>
    <message>
        <source>As the paper&apos;s Table V: reference ÷ this run × 100 %; 100 % means equal.</source>
        <translation>Wie in Tabelle V des Artikels: Referenz ÷ dieser Durchlauf × 100 %; 100 % bedeutet gleich.</translation>
    </message>
    <message>
        <source>Component</source>
        <translation>Komponente</translation>
    </message>
    <message>
        <source>μ (%1)</source>
        <translation>μ (%1)</translation>
    </message>
    <message>
        <source>σ (%1)</source>
        <translation>σ (%1)</translation>
    </message>
    <message>
        <source>Ref. μ (%1)</source>
        <translation>Ref. μ (%1)</translation>
    </message>
    <message>
        <source>Ref. σ (%1)</source>
        <translation>Ref. σ (%1)</translation>
    </message>
    <message>
        <source>Δμ (%)</source>
        <translation>Δμ (%)</translation>
    </message>
    <message>
        <source>Δσ (%)</source>
        <translation>Δσ (%)</translation>
    </message>
    <message>
        <source>Shift (%1)</source>
        <translation>Verschiebung (%1)</translation>
    </message>
    <message>
        <source>A static test needs at least 2 samples.</source>
        <translation>Ein statischer Test erfordert mindestens 2 Messwerte.</translation>
    </message>
    <message>
        <source>Connect a sensor first: the static test reads the streaming sensor.</source>
        <translation>Verbinden Sie zuerst einen Sensor: Der statische Test liest den aktiven Sensor.</translation>
    </message>
    <message>
        <source>Static test cancelled after %1 samples.</source>
        <translation>Statischer Test nach %1 Messwerten abgebrochen.</translation>
    </message>
    <message>
        <source>previous run</source>
        <translation>vorheriger Durchlauf</translation>
    </message>
    <message>
        <source>There is no static test result to save yet.</source>
        <translation>Es gibt noch kein Ergebnis eines statischen Tests zum Speichern.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::EvaluationModel</name>
    <message>
        <source>With the room known every estimate is restricted to the true room.</source>
        <translation>Bei bekanntem Raum wird jede Schätzung auf den wahren Raum beschränkt.</translation>
    </message>
    <message numerus="yes">
        <source>%n test position(s)</source>
        <translation>
            <numerusform>%n Testposition</numerusform>
            <numerusform>%n Testpositionen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n component(s) in the measurement model</source>
        <translation>
            <numerusform>%n Komponente im Messmodell</numerusform>
            <numerusform>%n Komponenten im Messmodell</numerusform>
        </translation>
    </message>
    <message>
        <source>Mean [m]</source>
        <translation>Mittel [m]</translation>
    </message>
    <message>
        <source>Median [m]</source>
        <translation>Median [m]</translation>
    </message>
    <message>
        <source>90th percentile [m]</source>
        <translation>90. Perzentil [m]</translation>
    </message>
    <message>
        <source>Min [m]</source>
        <translation>Min. [m]</translation>
    </message>
    <message>
        <source>Max [m]</source>
        <translation>Max. [m]</translation>
    </message>
    <message>
        <source>Within 1 m [%]</source>
        <translation>Innerhalb 1 m [%]</translation>
    </message>
    <message>
        <source>Room correct [%]</source>
        <translation>Raum richtig [%]</translation>
    </message>
    <message>
        <source>No site is open.</source>
        <translation>Kein Standort geöffnet.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>N/A</source>
        <translation>k. A.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::FieldStatisticsModel</name>
    <message>
        <source>sample standard deviation over the fingerprints (Tables VII-VIII)</source>
        <translation>Stichproben-Standardabweichung über die Fingerabdrücke (Tabellen VII–VIII)</translation>
    </message>
    <message>
        <source>fingerprints with a value of this component</source>
        <translation>Fingerabdrücke mit einem Wert dieser Komponente</translation>
    </message>
    <message>
        <source>Std [%1]</source>
        <translation>SD [%1]</translation>
    </message>
    <message>
        <source>Mean [%1]</source>
        <translation>Mittel [%1]</translation>
    </message>
    <message>
        <source>Min [%1]</source>
        <translation>Min. [%1]</translation>
    </message>
    <message>
        <source>Max [%1]</source>
        <translation>Max. [%1]</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
</context>
<context>
    <name>lodestone::models::FingerprintTableModel</name>
    <message numerus="yes">
        <source>%n sample(s) from %1</source>
        <translation>
            <numerusform>%n Messwert von %1</numerusform>
            <numerusform>%n Messwerte von %1</numerusform>
        </translation>
    </message>
    <message>
        <source>standard deviation of F over the samples of the cell</source>
        <translation>Standardabweichung von F über die Messwerte der Zelle</translation>
    </message>
    <message>
        <source>number of samples averaged</source>
        <translation>Anzahl der gemittelten Messwerte</translation>
    </message>
    <message>
        <source>x [m]</source>
        <translation>x [m]</translation>
    </message>
    <message>
        <source>y [m]</source>
        <translation>y [m]</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Raum</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>F [%1]</source>
        <translation>F [%1]</translation>
    </message>
    <message>
        <source>X&apos; [%1]</source>
        <translation>X&apos; [%1]</translation>
    </message>
    <message>
        <source>Y&apos; [%1]</source>
        <translation>Y&apos; [%1]</translation>
    </message>
    <message>
        <source>Z&apos; [%1]</source>
        <translation>Z&apos; [%1]</translation>
    </message>
    <message>
        <source>H&apos; [%1]</source>
        <translation>H&apos; [%1]</translation>
    </message>
    <message>
        <source>σF [%1]</source>
        <translation>σF [%1]</translation>
    </message>
</context>
<context>
    <name>lodestone::models::GpMapStore</name>
    <message>
        <source>No site is open.</source>
        <translation>Es ist kein Standort geöffnet.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::HeatmapModel</name>
    <message>
        <source>Δ%1 [%2]</source>
        <translation>Δ%1 [%2]</translation>
    </message>
    <message>
        <source>%1 [%2]</source>
        <translation>%1 [%2]</translation>
    </message>
    <message>
        <source>No site is open.</source>
        <translation>Kein Standort geöffnet.</translation>
    </message>
    <message>
        <source>No fingerprint of this site has %1.</source>
        <translation>Kein Fingerabdruck dieses Standorts hat %1.</translation>
    </message>
    <message>
        <source>No grid cell was measured in both surveys.</source>
        <translation>Keine Rasterzelle wurde in beiden Vermessungen gemessen.</translation>
    </message>
    <message>
        <source>sd of %1 [%2]</source>
        <translation>SD von %1 [%2]</translation>
    </message>
    <message>
        <source>No Gaussian-process map: %1</source>
        <translation>Keine Gauß-Prozess-Karte: %1</translation>
    </message>
</context>
<context>
    <name>lodestone::models::IoError</name>
    <message>
        <source>The file was not found.</source>
        <translation>Die Datei wurde nicht gefunden.</translation>
    </message>
    <message>
        <source>This is not a Lodestone file.</source>
        <translation>Dies ist keine Lodestone-Datei.</translation>
    </message>
    <message>
        <source>The file was written by a newer Lodestone; update Lodestone to open it.</source>
        <translation>Die Datei wurde von einem neueren Lodestone geschrieben; aktualisieren Sie Lodestone, um sie zu öffnen.</translation>
    </message>
    <message>
        <source>The file is damaged; it was left as it is.</source>
        <translation>Die Datei ist beschädigt; sie wurde unverändert gelassen.</translation>
    </message>
    <message>
        <source>The file&apos;s content is not in the expected format.</source>
        <translation>Der Inhalt der Datei hat nicht das erwartete Format.</translation>
    </message>
    <message>
        <source>The file could not be written.</source>
        <translation>Die Datei konnte nicht geschrieben werden.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::LiveLocalizationModel</name>
    <message>
        <source>Off the map: for %1 s or longer, even the best-matching fingerprint differs from the reading by more than %2 σ in at least one of the compared components. A correct map explains a reading within 4 σ with probability 99.99 %; beyond it the device is outside the surveyed area, the sensor is not calibrated, or the room changed.</source>
        <translation>Außerhalb der Karte: Seit %1 s oder länger weicht selbst der am besten passende Fingerabdruck in mindestens einer der verglichenen Komponenten um mehr als %2 σ von der Messung ab. Eine korrekte Karte erklärt eine Messung mit einer Wahrscheinlichkeit von 99,99 % innerhalb von 4 σ; darüber hinaus befindet sich das Gerät außerhalb des vermessenen Bereichs, der Sensor ist nicht kalibriert oder der Raum hat sich verändert.</translation>
    </message>
    <message>
        <source>Chosen by hand; automatic would compare %1. %2</source>
        <translation>Manuell gewählt; automatisch würde %1 verglichen. %2</translation>
    </message>
    <message>
        <source>The site has no fingerprints to localize against.</source>
        <translation>Der Standort hat keine Fingerabdrücke, gegen die lokalisiert werden kann.</translation>
    </message>
    <message>
        <source>Sample not localized: %1.</source>
        <translation>Messwert nicht lokalisiert: %1.</translation>
    </message>
    <message>
        <source>Outside the map&apos;s band: for %1 s or longer, the reading&apos;s F differs from the Gaussian-process map at the best match by more than %2 times the sd the map expects of a reading there. The map predicts a reading within 3 sd with probability 99.7 %; beyond it the field has changed since the survey (moved furniture, new steel) or the sensor has an offset.</source>
        <translation>Außerhalb des Bands der Karte: %1 s oder länger weicht das F der Messung an der besten Übereinstimmung um mehr als das %2-Fache der SD, die die Karte dort von einer Messung erwartet, von der Gauß-Prozess-Karte ab. Die Karte sagt eine Messung innerhalb von 3 SD mit Wahrscheinlichkeit 99,7 % voraus; darüber hinaus hat sich das Feld seit der Erfassung verändert (verschobene Möbel, neuer Stahl) oder der Sensor hat einen Offset.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::PlanEditor</name>
    <message>
        <source>Floor plans (*.png *.jpg *.jpeg *.pdf);;All files (*)</source>
        <translation>Grundrisse (*.png *.jpg *.jpeg *.pdf);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Floor plans (*.png *.jpg *.jpeg);;All files (*)</source>
        <translation>Grundrisse (*.png *.jpg *.jpeg);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>No site is open.</source>
        <translation>Kein Standort geöffnet.</translation>
    </message>
    <message>
        <source>The change could not be recorded.</source>
        <translation>Die Änderung konnte nicht gespeichert werden.</translation>
    </message>
    <message>
        <source>%1: not a readable PDF file.</source>
        <translation>%1: keine lesbare PDF-Datei.</translation>
    </message>
    <message numerus="yes">
        <source>%1 has %n page(s); page %2 does not exist.</source>
        <translation>
            <numerusform>%1 hat %n Seite; Seite %2 existiert nicht.</numerusform>
            <numerusform>%1 hat %n Seiten; Seite %2 existiert nicht.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: page %2 could not be rendered.</source>
        <translation>%1: Seite %2 konnte nicht gerendert werden.</translation>
    </message>
    <message>
        <source>This build of Lodestone cannot read PDF files (it was built without Qt PDF, Debian package qt6-pdf-dev). Export the page as PNG and import that.</source>
        <translation>Dieser Build von Lodestone kann keine PDF-Dateien lesen (er wurde ohne Qt PDF gebaut, Debian-Paket qt6-pdf-dev). Exportieren Sie die Seite als PNG und importieren Sie diese.</translation>
    </message>
    <message>
        <source>%1: cannot be read (%2).</source>
        <translation>%1: kann nicht gelesen werden (%2).</translation>
    </message>
    <message>
        <source>%1: not a PNG or JPEG image Lodestone can read.</source>
        <translation>%1: kein PNG- oder JPEG-Bild, das Lodestone lesen kann.</translation>
    </message>
    <message>
        <source>Import floor plan %1</source>
        <translation>Grundriss %1 importieren</translation>
    </message>
    <message>
        <source>Set plan scale to %1 m/px</source>
        <translation>Planmaßstab auf %1 m/px setzen</translation>
    </message>
    <message>
        <source>The new scale could not be recorded.</source>
        <translation>Der neue Maßstab konnte nicht gespeichert werden.</translation>
    </message>
    <message>
        <source>The origin must be a point on the plan.</source>
        <translation>Der Ursprung muss ein Punkt auf dem Plan sein.</translation>
    </message>
    <message>
        <source>Move the site origin</source>
        <translation>Standortursprung verschieben</translation>
    </message>
    <message>
        <source>The new origin could not be recorded.</source>
        <translation>Der neue Ursprung konnte nicht gespeichert werden.</translation>
    </message>
    <message>
        <source>The grid cell must be between 0.1 m and 10 m.</source>
        <translation>Die Rasterzelle muss zwischen 0,1 m und 10 m groß sein.</translation>
    </message>
    <message>
        <source>Set grid to %1 m</source>
        <translation>Raster auf %1 m setzen</translation>
    </message>
    <message>
        <source>Room %1</source>
        <translation>Raum %1</translation>
    </message>
    <message>
        <source>There is already a room called %1.</source>
        <translation>Es gibt bereits einen Raum namens %1.</translation>
    </message>
    <message>
        <source>A room needs at least three corners around a real area.</source>
        <translation>Ein Raum benötigt mindestens drei Ecken um eine echte Fläche.</translation>
    </message>
    <message>
        <source>Add room %1</source>
        <translation>Raum %1 hinzufügen</translation>
    </message>
    <message>
        <source>An obstacle needs an area (drag two opposite corners).</source>
        <translation>Ein Hindernis benötigt eine Fläche (ziehen Sie zwei gegenüberliegende Ecken).</translation>
    </message>
    <message>
        <source>Mark obstacle</source>
        <translation>Hindernis markieren</translation>
    </message>
    <message>
        <source>Remove room %1</source>
        <translation>Raum %1 entfernen</translation>
    </message>
    <message>
        <source>Remove obstacle</source>
        <translation>Hindernis entfernen</translation>
    </message>
    <message>
        <source>Click a point away from the origin, in the direction the site&apos;s x axis should run.</source>
        <translation>Einen Punkt abseits des Ursprungs anklicken, in der Richtung, in der die x-Achse des Standorts verlaufen soll.</translation>
    </message>
    <message>
        <source>Turn the site x axis to %1°</source>
        <translation>x-Achse des Standorts auf %1° drehen</translation>
    </message>
    <message>
        <source>The new axis direction could not be recorded.</source>
        <translation>Die neue Achsrichtung konnte nicht gespeichert werden.</translation>
    </message>
    <message>
        <source>The latitude must be between -89° and 89°.</source>
        <translation>Der Breitengrad muss zwischen -89° und 89° liegen.</translation>
    </message>
    <message>
        <source>The longitude must be between -180° and 180°.</source>
        <translation>Der Längengrad muss zwischen -180° und 180° liegen.</translation>
    </message>
    <message>
        <source>The bearing must be a number of degrees.</source>
        <translation>Die Richtung muss eine Gradzahl sein.</translation>
    </message>
    <message>
        <source>Set geo-reference</source>
        <translation>Georeferenz festlegen</translation>
    </message>
    <message>
        <source>Remove geo-reference</source>
        <translation>Georeferenz entfernen</translation>
    </message>
</context>
<context>
    <name>lodestone::models::ProjectModel</name>
    <message>
        <source>%1: could not be read (%2).</source>
        <translation>%1: konnte nicht gelesen werden (%2).</translation>
    </message>
    <message>
        <source>%1: could not be written (%2).</source>
        <translation>%1: konnte nicht geschrieben werden (%2).</translation>
    </message>
    <message>
        <source>Cannot create the autosave folder %1: nothing was recorded.</source>
        <translation>Der Ordner für automatische Sicherungen %1 kann nicht angelegt werden: Es wurde nichts gespeichert.</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <source>Cannot write the project file (%1): nothing was recorded.</source>
        <translation>Die Projektdatei kann nicht geschrieben werden (%1): Es wurde nichts gespeichert.</translation>
    </message>
    <message>
        <source>The change was not recorded: %1</source>
        <translation>Die Änderung wurde nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>The fingerprint to delete is no longer in the project.</source>
        <translation>Der zu löschende Fingerabdruck ist nicht mehr im Projekt.</translation>
    </message>
    <message>
        <source>The fingerprint to change is no longer in the project.</source>
        <translation>Der zu ändernde Fingerabdruck ist nicht mehr im Projekt.</translation>
    </message>
    <message>
        <source>The walk to delete is no longer in the project.</source>
        <translation>Die zu löschende Begehung ist nicht mehr im Projekt.</translation>
    </message>
    <message>
        <source>The calibration was not recorded: %1</source>
        <translation>Die Kalibrierung wurde nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>The new plan frame was not recorded (the old one is kept): %1</source>
        <translation>Der neue Planrahmen wurde nicht gespeichert (der alte bleibt erhalten): %1</translation>
    </message>
    <message>
        <source>A floor needs a name.</source>
        <translation>Eine Etage braucht einen Namen.</translation>
    </message>
    <message>
        <source>There is already a floor called “%1”; choose another name.</source>
        <translation>Es gibt bereits eine Etage namens „%1“; wählen Sie einen anderen Namen.</translation>
    </message>
    <message>
        <source>The floor was not added: %1</source>
        <translation>Die Etage wurde nicht hinzugefügt: %1</translation>
    </message>
    <message>
        <source>The floor was not removed: %1</source>
        <translation>Die Etage wurde nicht entfernt: %1</translation>
    </message>
    <message>
        <source>Add floor %1</source>
        <translation>Etage %1 hinzufügen</translation>
    </message>
    <message>
        <source>The floor could not be recorded in the project file.</source>
        <translation>Die Etage konnte nicht in der Projektdatei gespeichert werden.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::ReportModel</name>
    <message>
        <source>No report: %1.</source>
        <translation>Kein Bericht: %1.</translation>
    </message>
    <message>
        <source>%1, route %2 (Table XI)</source>
        <translation>%1, Route %2 (Tabelle XI)</translation>
    </message>
    <message>
        <source>%1, room known (Table X)</source>
        <translation>%1, Raum bekannt (Tabelle X)</translation>
    </message>
    <message>
        <source>%1, room unknown (Table IX)</source>
        <translation>%1, Raum unbekannt (Tabelle IX)</translation>
    </message>
    <message>
        <source>%1, room known</source>
        <translation>%1, Raum bekannt</translation>
    </message>
    <message>
        <source>Build the report first.</source>
        <translation>Erstellen Sie zuerst den Bericht.</translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation>%1 kann nicht geschrieben werden.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::RouteModel</name>
    <message>
        <source>The site has no fingerprints to estimate a route against.</source>
        <translation>Der Standort hat keine Fingerabdrücke, gegen die eine Route geschätzt werden kann.</translation>
    </message>
    <message>
        <source>The site has no recorded walk. Record or import a route with ground truth first.</source>
        <translation>Der Standort hat keine aufgezeichnete Begehung. Zeichnen Sie zuerst eine Route mit Ground Truth auf oder importieren Sie eine.</translation>
    </message>
    <message>
        <source>No route point could be estimated: %1</source>
        <translation>Kein Routenpunkt konnte geschätzt werden: %1</translation>
    </message>
    <message>
        <source>N/A</source>
        <translation>k. A.</translation>
    </message>
    <message>
        <source>room known
%1</source>
        <translation>Raum bekannt
%1</translation>
    </message>
    <message>
        <source>global
%1</source>
        <translation>global
%1</translation>
    </message>
    <message>
        <source>mean [m]</source>
        <translation>Mittel [m]</translation>
    </message>
    <message>
        <source>median [m]</source>
        <translation>Median [m]</translation>
    </message>
    <message>
        <source>90th percentile [m]</source>
        <translation>90. Perzentil [m]</translation>
    </message>
    <message>
        <source>min [m]</source>
        <translation>Min. [m]</translation>
    </message>
    <message>
        <source>max [m]</source>
        <translation>Max. [m]</translation>
    </message>
    <message>
        <source>&lt; 1 m [%]</source>
        <translation>&lt; 1 m [%]</translation>
    </message>
    <message>
        <source>room [%]</source>
        <translation>Raum [%]</translation>
    </message>
    <message>
        <source>route points</source>
        <translation>Routenpunkte</translation>
    </message>
</context>
<context>
    <name>lodestone::models::SensorStatisticsModel</name>
    <message>
        <source>Quantity</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <source>No sensor</source>
        <translation>Kein Sensor</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Quelle</translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Messwerte</translation>
    </message>
    <message>
        <source>Rate (Hz)</source>
        <translation>Rate (Hz)</translation>
    </message>
    <message>
        <source>Last sample (s ago)</source>
        <translation>Letzter Messwert (vor s)</translation>
    </message>
    <message>
        <source>Gaps</source>
        <translation>Lücken</translation>
    </message>
    <message>
        <source>Dropped (estimated)</source>
        <translation>Verworfen (geschätzt)</translation>
    </message>
    <message>
        <source>Bytes received</source>
        <translation>Empfangene Bytes</translation>
    </message>
    <message>
        <source>Reconnects</source>
        <translation>Neuverbindungen</translation>
    </message>
    <message>
        <source>Parse errors</source>
        <translation>Parse-Fehler</translation>
    </message>
    <message>
        <source>  %1</source>
        <translation>  %1</translation>
    </message>
    <message>
        <source>Start-up lines skipped</source>
        <translation>Übersprungene Startzeilen</translation>
    </message>
</context>
<context>
    <name>lodestone::models::SiteStatisticsModel</name>
    <message>
        <source>σ %1 [%2]</source>
        <translation>σ %1 [%2]</translation>
    </message>
    <message>
        <source>Standard deviation of %1 over the site&apos;s fingerprints (paper, Tables VII–VIII)</source>
        <translation>Standardabweichung von %1 über die Fingerabdrücke des Standorts (Artikel, Tabellen VII–VIII)</translation>
    </message>
    <message>
        <source>Grid cells holding at least one fingerprint</source>
        <translation>Rasterzellen mit mindestens einem Fingerabdruck</translation>
    </message>
    <message>
        <source>Surveyed cells times the cell area</source>
        <translation>Vermessene Zellen mal Zellenfläche</translation>
    </message>
    <message>
        <source>Sum of the room outlines drawn on the plan</source>
        <translation>Summe der im Plan gezeichneten Raumumrisse</translation>
    </message>
    <message>
        <source>Fingerprints</source>
        <translation>Fingerabdrücke</translation>
    </message>
    <message>
        <source>Surveyed cells</source>
        <translation>Vermessene Zellen</translation>
    </message>
    <message>
        <source>Cell size [m]</source>
        <translation>Zellengröße [m]</translation>
    </message>
    <message>
        <source>Surveyed area [m²]</source>
        <translation>Vermessene Fläche [m²]</translation>
    </message>
    <message>
        <source>Room area [m²]</source>
        <translation>Raumfläche [m²]</translation>
    </message>
</context>
<context>
    <name>lodestone::models::SlamModel</name>
    <message>
        <source>The connected source (%1) delivers magnetometer and IMU samples without odometry.</source>
        <translation>Die verbundene Quelle (%1) liefert Magnetometer- und IMU-Messwerte ohne Odometrie.</translation>
    </message>
    <message>
        <source>No live source is connected.</source>
        <translation>Keine Live-Quelle verbunden.</translation>
    </message>
    <message>
        <source>RatSLAM needs odometry with every reading, and pedestrian dead reckoning needs the whole walk (to pick the heading axis), so live SLAM is not available yet: record the walk, then replay it here with PDR or wheel odometry.</source>
        <translation>RatSLAM benötigt Odometrie zu jeder Messung, und die Koppelnavigation für Fußgänger benötigt die ganze Begehung (um die Kursachse zu wählen), daher ist Live-SLAM noch nicht verfügbar: Zeichnen Sie die Begehung auf und spielen Sie sie dann hier mit PDR oder Radodometrie ab.</translation>
    </message>
    <message>
        <source>The input has odometry or readings for only part of its %1 steps.</source>
        <translation>Die Eingabe hat Odometrie oder Messungen nur für einen Teil ihrer %1 Schritte.</translation>
    </message>
    <message>
        <source>RatSLAM stopped at step %1: %2</source>
        <translation>RatSLAM bei Schritt %1 angehalten: %2</translation>
    </message>
    <message>
        <source>Nothing to export: the run has not started.</source>
        <translation>Nichts zu exportieren: Der Lauf hat nicht begonnen.</translation>
    </message>
    <message>
        <source>Export to %1 failed: %2</source>
        <translation>Export nach %1 fehlgeschlagen: %2</translation>
    </message>
</context>
<context>
    <name>lodestone::models::SourceManager</name>
    <message>
        <source>The stored calibration of %1 cannot be used: %2</source>
        <translation>Die gespeicherte Kalibrierung von %1 kann nicht verwendet werden: %2</translation>
    </message>
</context>
<context>
    <name>lodestone::models::SurveyGuidanceModel</name>
    <message>
        <source>No walkable cells: draw the rooms on the floor plan first.</source>
        <translation>Keine begehbaren Zellen: zeichnen Sie zuerst die Räume in den Grundriss.</translation>
    </message>
    <message>
        <source>%1 % of the walkable area known to %2 %3</source>
        <translation>%1 % der begehbaren Fläche auf %2 %3 bekannt</translation>
    </message>
    <message>
        <source>The map confidence appears after the first 3 cells (%1).</source>
        <translation>Das Kartenvertrauen erscheint nach den ersten 3 Zellen (%1).</translation>
    </message>
</context>
<context>
    <name>lodestone::models::SurveyModel</name>
    <message>
        <source>(%1, %2) m</source>
        <translation>(%1, %2) m</translation>
    </message>
    <message>
        <source>empty</source>
        <translation>leer</translation>
    </message>
    <message>
        <source>capturing</source>
        <translation>wird erfasst</translation>
    </message>
    <message>
        <source>done</source>
        <translation>fertig</translation>
    </message>
    <message>
        <source>warned</source>
        <translation>mit Warnung</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>%1 is outside the survey area (no room there, or an obstacle).</source>
        <translation>%1 liegt außerhalb des Vermessungsbereichs (dort ist kein Raum oder ein Hindernis).</translation>
    </message>
    <message>
        <source>Capturing %1: hold the sensor still.</source>
        <translation>%1 wird erfasst: Halten Sie den Sensor still.</translation>
    </message>
    <message>
        <source>Capture cancelled; nothing was stored.</source>
        <translation>Erfassung abgebrochen; es wurde nichts gespeichert.</translation>
    </message>
    <message>
        <source>The capture at %1 could not be stored.</source>
        <translation>Die Erfassung bei %1 konnte nicht gespeichert werden.</translation>
    </message>
    <message>
        <source>Captured %1: F = %2 µT, largest sd %3 µT.</source>
        <translation>%1 erfasst: F = %2 µT, größte SD %3 µT.</translation>
    </message>
    <message>
        <source>Unstable capture at %1: the sd of %2 is %3 µT (limit %4 µT). The sensor moved or something interfered; re-capture the cell.</source>
        <translation>Instabile Erfassung bei %1: Die SD von %2 beträgt %3 µT (Grenze %4 µT). Der Sensor wurde bewegt oder etwas hat gestört; erfassen Sie die Zelle erneut.</translation>
    </message>
    <message>
        <source>Capture at %1 abandoned: %2 Nothing was stored; it restarts when the sensor streams again.</source>
        <translation>Erfassung bei %1 abgebrochen: %2 Es wurde nichts gespeichert; sie startet neu, sobald der Sensor wieder Daten liefert.</translation>
    </message>
    <message>
        <source>The sensor is back: resuming the capture at %1.</source>
        <translation>Der Sensor ist wieder da: Die Erfassung bei %1 wird fortgesetzt.</translation>
    </message>
    <message>
        <source>%1 of %2 cells (%3 %)</source>
        <translation>%1 von %2 Zellen (%3 %)</translation>
    </message>
    <message numerus="yes">
        <source>, %n unstable</source>
        <translation>
            <numerusform>, %n instabil</numerusform>
            <numerusform>, %n instabil</numerusform>
        </translation>
    </message>
    <message>
        <source>Survey complete</source>
        <translation>Vermessung abgeschlossen</translation>
    </message>
    <message>
        <source> (capture time only)</source>
        <translation> (nur Erfassungszeit)</translation>
    </message>
    <message>
        <source>Time left: unknown until two cells are captured</source>
        <translation>Verbleibende Zeit: unbekannt, bis zwei Zellen erfasst sind</translation>
    </message>
    <message numerus="yes">
        <source>About %n s left</source>
        <translation>
            <numerusform>Noch etwa %n s</numerusform>
            <numerusform>Noch etwa %n s</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>About %n min left</source>
        <translation>
            <numerusform>Noch etwa %n min</numerusform>
            <numerusform>Noch etwa %n min</numerusform>
        </translation>
    </message>
    <message>
        <source>About %1 h %2 min left</source>
        <translation>Noch etwa %1 h %2 min</translation>
    </message>
</context>
<context>
    <name>lodestone::models::SurveyWalkModel</name>
    <message>
        <source>The sensor stopped during the walk: finish it to keep what was recorded, or cancel.</source>
        <translation>Der Sensor hat während der Begehung angehalten: Stellen Sie sie fertig, um das Aufgezeichnete zu behalten, oder brechen Sie ab.</translation>
    </message>
    <message>
        <source>Walk cancelled: another site was chosen.</source>
        <translation>Begehung abgebrochen: Ein anderer Standort wurde gewählt.</translation>
    </message>
    <message>
        <source>A walk is already being recorded.</source>
        <translation>Es wird bereits eine Begehung aufgezeichnet.</translation>
    </message>
    <message>
        <source>There is no site to walk in.</source>
        <translation>Es gibt keinen Standort für eine Begehung.</translation>
    </message>
    <message>
        <source>No sensor is streaming: connect one on the Sensor page.</source>
        <translation>Kein Sensor liefert Daten: Verbinden Sie einen auf der Seite „Sensor“.</translation>
    </message>
    <message>
        <source>Walk %1</source>
        <translation>Begehung %1</translation>
    </message>
    <message>
        <source>Recording a walk: click the plan where you are each time you pass a landmark.</source>
        <translation>Begehung wird aufgezeichnet: Klicken Sie jedes Mal, wenn Sie einen Orientierungspunkt passieren, auf Ihre Position im Plan.</translation>
    </message>
    <message>
        <source>No sample yet: wait for the sensor.</source>
        <translation>Noch kein Messwert: Warten Sie auf den Sensor.</translation>
    </message>
    <message>
        <source>No walk is being recorded.</source>
        <translation>Es wird keine Begehung aufgezeichnet.</translation>
    </message>
    <message>
        <source>The walk needs at least two waypoints to place its samples; it was not stored.</source>
        <translation>Die Begehung benötigt mindestens zwei Wegpunkte, um ihre Messwerte zu platzieren; sie wurde nicht gespeichert.</translation>
    </message>
    <message numerus="yes">
        <source>Walk stored: %n samples.</source>
        <translation>
            <numerusform>Begehung gespeichert: %n Messwert.</numerusform>
            <numerusform>Begehung gespeichert: %n Messwerte.</numerusform>
        </translation>
    </message>
    <message>
        <source>This site has no walks to bin.</source>
        <translation>Dieser Standort hat keine Begehungen zum Zusammenfassen.</translation>
    </message>
    <message numerus="yes">
        <source>Bin %n walk(s)</source>
        <translation>
            <numerusform>%n Begehung zusammenfassen</numerusform>
            <numerusform>%n Begehungen zusammenfassen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Binned %n walk(s): </source>
        <translation>
            <numerusform>%n Begehung zusammengefasst: </numerusform>
            <numerusform>%n Begehungen zusammengefasst: </numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n new fingerprint(s)</source>
        <translation>
            <numerusform>%n neuer Fingerabdruck</numerusform>
            <numerusform>%n neue Fingerabdrücke</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n cell(s) already captured kept</source>
        <translation>
            <numerusform>, %n bereits erfasste Zelle beibehalten</numerusform>
            <numerusform>, %n bereits erfasste Zellen beibehalten</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>lodestone::report</name>
    <message>
        <source>Error [m]</source>
        <translation>Fehler [m]</translation>
    </message>
    <message>
        <source>Test positions [%]</source>
        <translation>Testpositionen [%]</translation>
    </message>
    <message>
        <source>Properties</source>
        <translation>Eigenschaften</translation>
    </message>
    <message>
        <source>sigma %1 µT, protocol %2, estimate %3, database %4 (%5 fingerprints)</source>
        <translation>Sigma %1 µT, Protokoll %2, Schätzung %3, Datenbank %4 (%5 Fingerabdrücke)</translation>
    </message>
    <message>
        <source>%1, room known</source>
        <translation>%1, Raum bekannt</translation>
    </message>
    <message>
        <source>Distance along the route [m]</source>
        <translation>Strecke entlang der Route [m]</translation>
    </message>
    <message>
        <source>%1 [µT]</source>
        <translation>%1 [µT]</translation>
    </message>
    <message>
        <source>route</source>
        <translation>Route</translation>
    </message>
    <message>
        <source>fingerprint</source>
        <translation>Fingerabdruck</translation>
    </message>
    <message>
        <source>%1, %2: room unknown</source>
        <translation>%1, %2: Raum unbekannt</translation>
    </message>
    <message>
        <source>%1: room known</source>
        <translation>%1: Raum bekannt</translation>
    </message>
    <message>
        <source>Lodestone evaluation report</source>
        <translation>Lodestone-Auswertungsbericht</translation>
    </message>
    <message>
        <source>Project: %1</source>
        <translation>Projekt: %1</translation>
    </message>
    <message>
        <source>(unnamed)</source>
        <translation>(unbenannt)</translation>
    </message>
    <message>
        <source>Algorithm 1 with the Gaussian kernel exp(-(z - z_db)^2 / (2 sigma^2)); sigma %1 µT; feasibility protocol %2 (%3); estimate %4; route points every %5.</source>
        <translation>Algorithmus 1 mit dem Gauß-Kern exp(-(z - z_db)^2 / (2 sigma^2)); Sigma %1 µT; Machbarkeitsprotokoll %2 (%3); Schätzung %4; Routenpunkte alle %5.</translation>
    </message>
    <message>
        <source>each test fingerprint left out of the database</source>
        <translation>jeder Test-Fingerabdruck aus der Datenbank herausgenommen</translation>
    </message>
    <message>
        <source>each test fingerprint kept in the database, as the paper</source>
        <translation>jeder Test-Fingerabdruck in der Datenbank belassen, wie im Artikel</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>sample</source>
        <translation>Messwert</translation>
    </message>
    <message>
        <source>Site %1</source>
        <translation>Standort %1</translation>
    </message>
    <message>
        <source>%1 fingerprints in %2 rooms; H and Z are %3.</source>
        <translation>%1 Fingerabdrücke in %2 Räumen; H und Z sind %3.</translation>
    </message>
    <message>
        <source>tilt-compensated</source>
        <translation>neigungskompensiert</translation>
    </message>
    <message>
        <source>in the sensor frame (H&apos;, Z&apos;)</source>
        <translation>im Sensorsystem (H&apos;, Z&apos;)</translation>
    </message>
    <message>
        <source>%1: F cell map</source>
        <translation>%1: F-Zellenkarte</translation>
    </message>
    <message>
        <source>Figure %1. Heatmap of F [µT], database %2 (%3 fingerprints), slashed cells unsurveyed.</source>
        <translation>Abbildung %1. Heatmap von F [µT], Datenbank %2 (%3 Fingerabdrücke), schraffierte Zellen nicht vermessen.</translation>
    </message>
    <message>
        <source>No Table X for %1: %2.</source>
        <translation>Keine Tabelle X für %1: %2.</translation>
    </message>
    <message>
        <source>Table X</source>
        <translation>Tabelle X</translation>
    </message>
    <message>
        <source>Table IX</source>
        <translation>Tabelle IX</translation>
    </message>
    <message>
        <source>room known</source>
        <translation>Raum bekannt</translation>
    </message>
    <message>
        <source>room unknown</source>
        <translation>Raum unbekannt</translation>
    </message>
    <message>
        <source>%1. %2, %3: components F | %4 | %5; %6.</source>
        <translation>%1. %2, %3: Komponenten F | %4 | %5; %6.</translation>
    </message>
    <message>
        <source>CDF of the error, %1, %2</source>
        <translation>CDF des Fehlers, %1, %2</translation>
    </message>
    <message>
        <source>Figure %1. Cumulative distribution of the error (%2, %3): green F, blue %4, red %5; %6.</source>
        <translation>Abbildung %1. Kumulative Verteilung des Fehlers (%2, %3): grün F, blau %4, rot %5; %6.</translation>
    </message>
    <message>
        <source>route %1, sigma %2 µT, estimate %3, points every %4, database %5 (%6 fingerprints)</source>
        <translation>Route %1, Sigma %2 µT, Schätzung %3, Punkte alle %4, Datenbank %5 (%6 Fingerabdrücke)</translation>
    </message>
    <message>
        <source>room known, %1</source>
        <translation>Raum bekannt, %1</translation>
    </message>
    <message>
        <source>global, %1</source>
        <translation>global, %1</translation>
    </message>
    <message>
        <source>Global</source>
        <translation>Global</translation>
    </message>
    <message>
        <source>Room known</source>
        <translation>Raum bekannt</translation>
    </message>
    <message>
        <source>Table XI. Route estimation, %1.</source>
        <translation>Tabelle XI. Routenschätzung, %1.</translation>
    </message>
    <message>
        <source>CDF of the route error, %1</source>
        <translation>CDF des Routenfehlers, %1</translation>
    </message>
    <message>
        <source>Figure %1. Cumulative distribution of the route error; solid global, dashed room known; %2.</source>
        <translation>Abbildung %1. Kumulative Verteilung des Routenfehlers; durchgezogen global, gestrichelt Raum bekannt; %2.</translation>
    </message>
    <message>
        <source>Figure %1. True route (blue) and estimated route (green) over the F map, for the component set with the lowest global mean error (named above the maps); left room unknown, right room known; %2.</source>
        <translation>Abbildung %1. Wahre Route (blau) und geschätzte Route (grün) über der F-Karte, für die Komponentenkombination mit dem geringsten globalen mittleren Fehler (über den Karten genannt); links Raum unbekannt, rechts Raum bekannt; %2.</translation>
    </message>
    <message>
        <source>correlation route vs fingerprint: X&apos; %1, Y&apos; %2, Z&apos; %3, F %4; mean of X&apos;, Y&apos;, Z&apos; %5 (the paper: 0.93); %6 route points within one grid cell of a fingerprint, %7 farther</source>
        <translation>Korrelation Route vs. Fingerabdruck: X&apos; %1, Y&apos; %2, Z&apos; %3, F %4; Mittel von X&apos;, Y&apos;, Z&apos; %5 (der Artikel: 0,93); %6 Routenpunkte innerhalb einer Rasterzelle um einen Fingerabdruck, %7 weiter entfernt</translation>
    </message>
    <message>
        <source>%1 along %2 and at the same fingerprints</source>
        <translation>%1 entlang %2 und an denselben Fingerabdrücken</translation>
    </message>
    <message>
        <source>Figure %1. %2 along the route and the fingerprint at the same positions; %3; %4.</source>
        <translation>Abbildung %1. %2 entlang der Route und der Fingerabdruck an denselben Positionen; %3; %4.</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>writing %1 failed</source>
        <translation>Schreiben von %1 fehlgeschlagen</translation>
    </message>
    <message>
        <source>%1 fingerprints in 1 room; H and Z are %2.</source>
        <translation>%1 Fingerabdrücke in 1 Raum; H und Z sind %2.</translation>
    </message>
    <message>
        <source>%1 fingerprints, no rooms marked; H and Z are %2.</source>
        <translation>%1 Fingerabdrücke, keine Räume markiert; H und Z sind %2.</translation>
    </message>
    <message>
        <source>steps detected on the walk&apos;s accelerometer (PDR)</source>
        <translation>auf dem Beschleunigungsmesser des Wegs erkannte Schritte (PDR)</translation>
    </message>
    <message>
        <source>simulated from the ground truth with drift (truth-noise)</source>
        <translation>aus der Referenz mit Drift simuliert (truth-noise)</translation>
    </message>
    <message>
        <source>Tracking</source>
        <translation>Tracking</translation>
    </message>
    <message>
        <source>Dead reckoning</source>
        <translation>Koppelnavigation</translation>
    </message>
    <message>
        <source>Tracking of route %1: particle filter on the F map (%2) from the true start, odometry %3; %4 lost events; errors every 1 s, beside the odometry alone.</source>
        <translation>Tracking der Route %1: Partikelfilter auf der F-Karte (%2) ab dem wahren Start, Odometrie %3; %4 Verlustereignisse; Fehler jede 1 s, neben der Odometrie allein.</translation>
    </message>
    <message>
        <source>Route %1 not tracked: %2</source>
        <translation>Route %1 nicht verfolgt: %2</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors</name>
    <message>
        <source>Unknown option &apos;%1&apos; for a %2: source (known: %3).</source>
        <translation>Unbekannte Option „%1“ für eine %2:-Quelle (bekannt: %3).</translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; must be a number from %3 to %4.</source>
        <translation>„%1=%2“ muss eine Zahl von %3 bis %4 sein.</translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; needs three value indices, like %1=0,1,2.</source>
        <translation>„%1=%2“ benötigt drei Wertindizes, etwa %1=0,1,2.</translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; is not a UUID.</source>
        <translation>„%1=%2“ ist keine UUID.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; applies only with protocol=shimmer3.</source>
        <translation>„%1“ gilt nur mit protocol=shimmer3.</translation>
    </message>
    <message>
        <source>&apos;calibration=%1&apos;: use device or datasheet.</source>
        <translation>„calibration=%1“: Verwenden Sie device oder datasheet.</translation>
    </message>
    <message>
        <source>protocol=%1 is a BLE profile; use a ble: source.</source>
        <translation>protocol=%1 ist ein BLE-Profil; verwenden Sie eine ble:-Quelle.</translation>
    </message>
    <message>
        <source>profile=gatt needs the notify characteristic: char=UUID.</source>
        <translation>profile=gatt benötigt die Notify-Charakteristik: char=UUID.</translation>
    </message>
    <message>
        <source>&apos;type=%1&apos;: use float32, int16, uint16 or int32.</source>
        <translation>„type=%1“: Verwenden Sie float32, int16, uint16 oder int32.</translation>
    </message>
    <message>
        <source>&apos;unit=%1&apos; is not a magnetometer unit (ut, nt, gauss, mg, counts).</source>
        <translation>„unit=%1“ ist keine Magnetometer-Einheit (ut, nt, gauss, mg, counts).</translation>
    </message>
    <message>
        <source>&apos;accel_unit=%1&apos;: use g or ms2.</source>
        <translation>„accel_unit=%1“: Verwenden Sie g oder ms2.</translation>
    </message>
    <message>
        <source>The Nordic UART Service carries text lines: use a line protocol (motioncal, vectornav, xyz, numeric) or auto.</source>
        <translation>Der Nordic UART Service überträgt Textzeilen: Verwenden Sie ein Zeilenprotokoll (motioncal, vectornav, xyz, numeric) oder auto.</translation>
    </message>
    <message>
        <source>Unknown BLE profile &apos;%1&apos; (thingy52, nus, sciencejournal, gatt).</source>
        <translation>Unbekanntes BLE-Profil „%1“ (thingy52, nus, sciencejournal, gatt).</translation>
    </message>
    <message>
        <source>&apos;random=%1&apos;: use 1 or 0.</source>
        <translation>„random=%1“: Verwenden Sie 1 oder 0.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a Bluetooth address (expected AA:BB:CC:DD:EE:FF).</source>
        <translation>„%1“ ist keine Bluetooth-Adresse (erwartet AA:BB:CC:DD:EE:FF).</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a Bluetooth source.</source>
        <translation>„%1“ ist keine Bluetooth-Quelle.</translation>
    </message>
    <message>
        <source>Protocol options rejected: %1</source>
        <translation>Protokolloptionen abgelehnt: %1</translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; is not a number.</source>
        <translation>„%1=%2“ ist keine Zahl.</translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; needs three column numbers from 0 to %3, like %1=0,1,2.</source>
        <translation>„%1=%2“ benötigt drei Spaltennummern von 0 bis %3, etwa %1=0,1,2.</translation>
    </message>
    <message>
        <source>Unknown protocol &apos;%1&apos; (motioncal, vectornav, xyz, numeric, shimmer3, or auto).</source>
        <translation>Unbekanntes Protokoll „%1“ (motioncal, vectornav, xyz, numeric, shimmer3 oder auto).</translation>
    </message>
    <message>
        <source>&apos;%1&apos; applies only with protocol=%2.</source>
        <translation>„%1“ gilt nur mit protocol=%2.</translation>
    </message>
    <message>
        <source>&apos;counts_per_ut&apos; must be positive.</source>
        <translation>„counts_per_ut“ muss positiv sein.</translation>
    </message>
    <message>
        <source>&apos;sep=%1&apos;: use auto, comma, semicolon, tab or space.</source>
        <translation>„sep=%1“: Verwenden Sie auto, comma, semicolon, tab oder space.</translation>
    </message>
    <message>
        <source>&apos;lines=%1&apos;: use raw, uni or auto.</source>
        <translation>„lines=%1“: Verwenden Sie raw, uni oder auto.</translation>
    </message>
    <message>
        <source>&apos;checksum=%1&apos;: use required or optional.</source>
        <translation>„checksum=%1“: Verwenden Sie required oder optional.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a source URI: it needs a scheme (serial:, bt:, ble:, replay:, sim:).</source>
        <translation>„%1“ ist keine Quell-URI: Sie benötigt ein Schema (serial:, bt:, ble:, replay:, sim:).</translation>
    </message>
    <message>
        <source>Option &apos;%1&apos; needs the form key=value.</source>
        <translation>Option „%1“ benötigt die Form key=value.</translation>
    </message>
    <message>
        <source>Option &apos;%1&apos; is given twice.</source>
        <translation>Option „%1“ ist doppelt angegeben.</translation>
    </message>
    <message>
        <source>A serial: source needs a device path, like serial:/dev/ttyUSB0.</source>
        <translation>Eine serial:-Quelle benötigt einen Gerätepfad, etwa serial:/dev/ttyUSB0.</translation>
    </message>
    <message>
        <source>&apos;baud=%1&apos; is not a baud rate.</source>
        <translation>„baud=%1“ ist keine Baudrate.</translation>
    </message>
    <message>
        <source>A bt: source needs a device address, like bt:00:11:22:33:44:55.</source>
        <translation>Eine bt:-Quelle benötigt eine Geräteadresse, etwa bt:00:11:22:33:44:55.</translation>
    </message>
    <message>
        <source>A ble: source needs a device address, like ble:C0:11:22:33:44:55.</source>
        <translation>Eine ble:-Quelle benötigt eine Geräteadresse, etwa ble:C0:11:22:33:44:55.</translation>
    </message>
    <message>
        <source>A replay: source needs a file, like replay:walk.csv.</source>
        <translation>Eine replay:-Quelle benötigt eine Datei, etwa replay:walk.csv.</translation>
    </message>
    <message>
        <source>&apos;speed&apos; must be 0 (as fast as possible) or positive.</source>
        <translation>„speed“ muss 0 (so schnell wie möglich) oder positiv sein.</translation>
    </message>
    <message>
        <source>The simulator knows one site: use sim:demo.</source>
        <translation>Der Simulator kennt einen Standort: Verwenden Sie sim:demo.</translation>
    </message>
    <message>
        <source>&apos;rate&apos; must be in (0, 1000] Hz.</source>
        <translation>„rate“ muss in (0, 1000] Hz liegen.</translation>
    </message>
    <message>
        <source>&apos;noise&apos; must not be negative.</source>
        <translation>„noise“ darf nicht negativ sein.</translation>
    </message>
    <message>
        <source>&apos;seed&apos; must be a whole number.</source>
        <translation>„seed“ muss eine ganze Zahl sein.</translation>
    </message>
    <message>
        <source>&apos;offset&apos; needs three values in uT, like offset=10,-5,3.</source>
        <translation>„offset“ benötigt drei Werte in uT, etwa offset=10,-5,3.</translation>
    </message>
    <message>
        <source>Unknown source scheme &apos;%1:&apos; (serial:, bt:, ble:, replay:, sim:).</source>
        <translation>Unbekanntes Quellschema „%1:“ (serial:, bt:, ble:, replay:, sim:).</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::BleSource</name>
    <message>
        <source>No BLE connection to %1 within %2 s. Is it switched on and in range?</source>
        <translation>Keine BLE-Verbindung zu %1 innerhalb von %2 s. Ist es eingeschaltet und in Reichweite?</translation>
    </message>
    <message>
        <source>BLE device %1 is not known to this computer. Scan for it first.</source>
        <translation>Das BLE-Gerät %1 ist diesem Computer nicht bekannt. Suchen Sie zuerst danach.</translation>
    </message>
    <message>
        <source>No usable Bluetooth adapter (is Bluetooth on?).</source>
        <translation>Kein nutzbarer Bluetooth-Adapter (ist Bluetooth eingeschaltet?).</translation>
    </message>
    <message>
        <source>Could not connect to %1 (out of range, switched off, connected to another host, or Bluetooth is off).</source>
        <translation>Verbindung zu %1 nicht möglich (außer Reichweite, ausgeschaltet, mit einem anderen Host verbunden oder Bluetooth ist aus).</translation>
    </message>
    <message>
        <source>%1 closed the connection.</source>
        <translation>%1 hat die Verbindung geschlossen.</translation>
    </message>
    <message>
        <source>%1 refused access (pairing needed?).</source>
        <translation>%1 hat den Zugriff verweigert (Kopplung erforderlich?).</translation>
    </message>
    <message>
        <source>Lodestone is not allowed to use Bluetooth.</source>
        <translation>Lodestone darf Bluetooth nicht verwenden.</translation>
    </message>
    <message>
        <source>The BLE connection to %1 failed.</source>
        <translation>Die BLE-Verbindung zu %1 ist fehlgeschlagen.</translation>
    </message>
    <message>
        <source>(Detail: %1)</source>
        <translation>(Detail: %1)</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a Bluetooth address (expected AA:BB:CC:DD:EE:FF).</source>
        <translation>„%1“ ist keine Bluetooth-Adresse (erwartet AA:BB:CC:DD:EE:FF).</translation>
    </message>
    <message>
        <source>%1 has no service %2. Is it the right device and profile?</source>
        <translation>%1 hat keinen Dienst %2. Ist es das richtige Gerät und Profil?</translation>
    </message>
    <message>
        <source>No service of %1 has the characteristic %2.</source>
        <translation>Kein Dienst von %1 hat die Charakteristik %2.</translation>
    </message>
    <message>
        <source>The service %1 of %2 has no characteristic %3.</source>
        <translation>Der Dienst %1 von %2 hat keine Charakteristik %3.</translation>
    </message>
    <message>
        <source>The characteristic %1 of %2 cannot notify.</source>
        <translation>Die Charakteristik %1 von %2 unterstützt keine Benachrichtigungen.</translation>
    </message>
    <message>
        <source>%1 has no writable motion configuration; its raw-data rate is left as it is.</source>
        <translation>%1 hat keine beschreibbare Bewegungskonfiguration; seine Rohdatenrate bleibt unverändert.</translation>
    </message>
    <message>
        <source>Enabling notifications on %1 reported an error; waiting for data anyway.</source>
        <translation>Das Aktivieren der Benachrichtigungen auf %1 meldete einen Fehler; es wird trotzdem auf Daten gewartet.</translation>
    </message>
    <message>
        <source>Writing to %1 failed.</source>
        <translation>Schreiben auf %1 fehlgeschlagen.</translation>
    </message>
    <message>
        <source>Service discovery on %1 failed.</source>
        <translation>Diensterkennung auf %1 fehlgeschlagen.</translation>
    </message>
    <message>
        <source>%1 disconnected during service discovery.</source>
        <translation>%1 wurde während der Diensterkennung getrennt.</translation>
    </message>
    <message>
        <source>Lost the BLE connection to %1.</source>
        <translation>BLE-Verbindung zu %1 verloren.</translation>
    </message>
    <message numerus="yes">
        <source>Gave up after %n reconnection attempt(s).</source>
        <translation>
            <numerusform>Nach %n Wiederverbindungsversuch aufgegeben.</numerusform>
            <numerusform>Nach %n Wiederverbindungsversuchen aufgegeben.</numerusform>
        </translation>
    </message>
    <message>
        <source>Reconnecting in %1 s (attempt %2).</source>
        <translation>Neue Verbindung in %1 s (Versuch %2).</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::BluetoothClassicSource</name>
    <message>
        <source>Bluetooth device %1 is not known to this computer. Pair it first (`bluetoothctl pair %1`) or scan for it.</source>
        <translation>Das Bluetooth-Gerät %1 ist diesem Computer nicht bekannt. Koppeln Sie es zuerst (`bluetoothctl pair %1`) oder suchen Sie danach.</translation>
    </message>
    <message>
        <source>%1 offers no serial port (SPP) service.</source>
        <translation>%1 bietet keinen Dienst für serielle Schnittstellen (SPP) an.</translation>
    </message>
    <message>
        <source>%1 closed the connection.</source>
        <translation>%1 hat die Verbindung geschlossen.</translation>
    </message>
    <message>
        <source>The Bluetooth link to %1 failed (out of range or switched off?).</source>
        <translation>Die Bluetooth-Verbindung zu %1 ist fehlgeschlagen (außer Reichweite oder ausgeschaltet?).</translation>
    </message>
    <message>
        <source>Lodestone is not allowed to use Bluetooth.</source>
        <translation>Lodestone darf Bluetooth nicht verwenden.</translation>
    </message>
    <message>
        <source>This system does not support RFCOMM connections.</source>
        <translation>Dieses System unterstützt keine RFCOMM-Verbindungen.</translation>
    </message>
    <message>
        <source>Could not connect to %1 over Bluetooth.</source>
        <translation>Verbindung zu %1 über Bluetooth nicht möglich.</translation>
    </message>
    <message>
        <source>(Detail: %1)</source>
        <translation>(Detail: %1)</translation>
    </message>
    <message>
        <source>stop streaming</source>
        <translation>Datenstrom stoppen</translation>
    </message>
    <message>
        <source>inquiry</source>
        <translation>Abfrage</translation>
    </message>
    <message>
        <source>set sensors</source>
        <translation>Sensoren einstellen</translation>
    </message>
    <message>
        <source>set sampling rate</source>
        <translation>Abtastrate einstellen</translation>
    </message>
    <message>
        <source>calibration read-out</source>
        <translation>Kalibrierung auslesen</translation>
    </message>
    <message>
        <source>start streaming</source>
        <translation>Datenstrom starten</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a Bluetooth address (expected AA:BB:CC:DD:EE:FF).</source>
        <translation>„%1“ ist keine Bluetooth-Adresse (erwartet AA:BB:CC:DD:EE:FF).</translation>
    </message>
    <message>
        <source>%1 did not answer the Shimmer3 &quot;%2&quot; command within %3 s. Is it a Shimmer3 with BtStream firmware (protocol=shimmer3)?</source>
        <translation>%1 hat auf den Shimmer3-Befehl „%2“ nicht innerhalb von %3 s geantwortet. Ist es ein Shimmer3 mit BtStream-Firmware (protocol=shimmer3)?</translation>
    </message>
    <message>
        <source>No connection to %1 within %2 s. Is it switched on, in range and paired?</source>
        <translation>Keine Verbindung zu %1 innerhalb von %2 s. Ist es eingeschaltet, in Reichweite und gekoppelt?</translation>
    </message>
    <message>
        <source>Lost the Bluetooth connection to %1.</source>
        <translation>Bluetooth-Verbindung zu %1 verloren.</translation>
    </message>
    <message numerus="yes">
        <source>Gave up after %n reconnection attempt(s).</source>
        <translation>
            <numerusform>Nach %n Wiederverbindungsversuch aufgegeben.</numerusform>
            <numerusform>Nach %n Wiederverbindungsversuchen aufgegeben.</numerusform>
        </translation>
    </message>
    <message>
        <source>Reconnecting in %1 s (attempt %2).</source>
        <translation>Neue Verbindung in %1 s (Versuch %2).</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::BluetoothScanner</name>
    <message>
        <source>Bluetooth is off. Turn it on (system settings, or `bluetoothctl power on`) and scan again.</source>
        <translation>Bluetooth ist aus. Schalten Sie es ein (Systemeinstellungen oder `bluetoothctl power on`) und suchen Sie erneut.</translation>
    </message>
    <message>
        <source>No Bluetooth adapter found. Plug one in, or check that it is not blocked (`rfkill list`).</source>
        <translation>Kein Bluetooth-Adapter gefunden. Schließen Sie einen an oder prüfen Sie, ob er blockiert ist (`rfkill list`).</translation>
    </message>
    <message>
        <source>Cannot talk to the Bluetooth service. Check that bluetoothd is running (`systemctl status bluetooth`).</source>
        <translation>Keine Verbindung zum Bluetooth-Dienst. Prüfen Sie, ob bluetoothd läuft (`systemctl status bluetooth`).</translation>
    </message>
    <message>
        <source>Lodestone is not allowed to use Bluetooth. Grant the Bluetooth permission and scan again.</source>
        <translation>Lodestone darf Bluetooth nicht verwenden. Erteilen Sie die Bluetooth-Berechtigung und suchen Sie erneut.</translation>
    </message>
    <message>
        <source>Bluetooth scanning needs the location service, which is off.</source>
        <translation>Die Bluetooth-Suche benötigt den Ortungsdienst, der ausgeschaltet ist.</translation>
    </message>
    <message>
        <source>Bluetooth discovery is not supported on this system.</source>
        <translation>Die Bluetooth-Suche wird auf diesem System nicht unterstützt.</translation>
    </message>
    <message>
        <source>Bluetooth discovery failed.</source>
        <translation>Die Bluetooth-Suche ist fehlgeschlagen.</translation>
    </message>
    <message>
        <source>(Detail: %1)</source>
        <translation>(Detail: %1)</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::ParsedStreamSource</name>
    <message>
        <source>No known sensor protocol in the first %1 bytes (%2). Check the baud rate, or choose the protocol by hand.</source>
        <translation>Kein bekanntes Sensorprotokoll in den ersten %1 Byte (%2). Prüfen Sie die Baudrate oder wählen Sie das Protokoll manuell.</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::RawLogRecorder</name>
    <message>
        <source>There is no source to record.</source>
        <translation>Es gibt keine Quelle zum Aufzeichnen.</translation>
    </message>
    <message>
        <source>Cannot write %1: the folder %2 does not exist or is not writable.</source>
        <translation>%1 kann nicht geschrieben werden: Der Ordner %2 existiert nicht oder ist nicht beschreibbar.</translation>
    </message>
    <message>
        <source>Recording stopped: %1</source>
        <translation>Aufzeichnung beendet: %1</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::ReplaySource</name>
    <message numerus="yes">
        <source>%n bad line(s) skipped; the first, line %1: %2</source>
        <translation>
            <numerusform>%n fehlerhafte Zeile übersprungen; die erste, Zeile %1: %2</numerusform>
            <numerusform>%n fehlerhafte Zeilen übersprungen; die erste, Zeile %1: %2</numerusform>
        </translation>
    </message>
    <message>
        <source>the unfinished last line was dropped</source>
        <translation>die unvollständige letzte Zeile wurde verworfen</translation>
    </message>
    <message>
        <source>%1 holds no samples to replay.</source>
        <translation>%1 enthält keine Messwerte zum Wiedergeben.</translation>
    </message>
    <message>
        <source>The walk &quot;%1&quot; has no samples to replay.</source>
        <translation>Die Begehung „%1“ hat keine Messwerte zum Wiedergeben.</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::SampleSource</name>
    <message>
        <source>Disconnected</source>
        <translation>Getrennt</translation>
    </message>
    <message>
        <source>Connecting</source>
        <translation>Verbindung wird hergestellt</translation>
    </message>
    <message>
        <source>Streaming</source>
        <translation>Datenstrom aktiv</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::SerialSource</name>
    <message>
        <source> (SN %1)</source>
        <translation> (SN %1)</translation>
    </message>
    <message>
        <source>%1 does not accept %2 baud: %3</source>
        <translation>%1 akzeptiert %2 Baud nicht: %3</translation>
    </message>
    <message>
        <source>cannot set %1 baud 8N1: %2</source>
        <translation>%1 Baud 8N1 kann nicht eingestellt werden: %2</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>%1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>the device stopped answering reads</source>
        <translation>das Gerät antwortet nicht mehr auf Lesezugriffe</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1 disconnected: %2</source>
        <translation>%1 getrennt: %2</translation>
    </message>
    <message>
        <source>%1 disconnected (%2); reconnecting.</source>
        <translation>%1 getrennt (%2); neue Verbindung wird hergestellt.</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::SimulatedSource</name>
    <message>
        <source>The simulated sensor needs a positive sample rate.</source>
        <translation>Der simulierte Sensor benötigt eine positive Abtastrate.</translation>
    </message>
    <message>
        <source>A simulated path needs at least one point and a positive speed.</source>
        <translation>Ein simulierter Pfad benötigt mindestens einen Punkt und eine positive Geschwindigkeit.</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Geomagnetic indoor surveying and localization</source>
        <translation>Geomagnetische Innenraumvermessung und -lokalisierung</translation>
    </message>
    <message>
        <source>Interface language: en, nl, fr or de (default: the system&apos;s)</source>
        <translation>Sprache der Oberfläche: en, nl, fr oder de (Standard: die des Systems)</translation>
    </message>
    <message>
        <source>Project file to open (default: the demo site)</source>
        <translation>Zu öffnende Projektdatei (Standard: der Demostandort)</translation>
    </message>
    <message>
        <source>Cannot open project</source>
        <translation>Projekt kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Showing the built-in demo site instead.</source>
        <translation>Stattdessen wird der integrierte Demostandort angezeigt.</translation>
    </message>
</context>
</TS>
