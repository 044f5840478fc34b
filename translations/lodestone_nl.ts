<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="nl_NL">
<context>
    <name>DatabaseExport</name>
    <message>
        <source>CSV (*.csv);;JSON (*.json);;GeoJSON (*.geojson);;GeoPackage (*.gpkg)</source>
        <translation>CSV (*.csv);;JSON (*.json);;GeoJSON (*.geojson);;GeoPackage (*.gpkg)</translation>
    </message>
    <message>
        <source>fingerprints</source>
        <translation>vingerafdrukken</translation>
    </message>
    <message>
        <source>No site is open.</source>
        <translation>Er is geen locatie geopend.</translation>
    </message>
    <message>
        <source>%1: choose a file ending in .csv, .json, .geojson or .gpkg.</source>
        <translation>%1: kies een bestand dat eindigt op .csv, .json, .geojson of .gpkg.</translation>
    </message>
    <message>
        <source>%1 has no geo-reference, and GeoJSON coordinates are longitude and latitude. Set one on the Floor plan page (Geo-reference…), or export as GeoPackage, which keeps the site&apos;s metres.</source>
        <translation>%1 heeft geen georeferentie, en GeoJSON-coördinaten zijn lengte- en breedtegraad. Stel er een in op de pagina Plattegrond (Georeferentie…), of exporteer als GeoPackage, dat de meters van de locatie behoudt.</translation>
    </message>
    <message>
        <source>Exported 1 fingerprint of %1 to %2.</source>
        <translation>1 vingerafdruk van %1 geëxporteerd naar %2.</translation>
    </message>
    <message>
        <source>Exported %1 fingerprints of %2 to %3.</source>
        <translation>%1 vingerafdrukken van %2 geëxporteerd naar %3.</translation>
    </message>
</context>
<context>
    <name>HeatmapExport</name>
    <message>
        <source>%1 could not be written (check the folder exists and is writable).</source>
        <translation>%1 kon niet worden geschreven (controleer of de map bestaat en beschrijfbaar is).</translation>
    </message>
</context>
<context>
    <name>PlanAxesItem</name>
    <message>
        <source>Site origin (x = 0, y = 0) and axes</source>
        <translation>Oorsprong van de locatie (x = 0, y = 0) en assen</translation>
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
        <translation>Lodestone-projecten (*.lodestone);;Alle bestanden (*)</translation>
    </message>
    <message>
        <source>Auto (detect from the first lines)</source>
        <translation>Automatisch (herkennen aan de eerste regels)</translation>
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
        <translation>Gelabelde X: Y: Z:-regels</translation>
    </message>
    <message>
        <source>Numeric columns (uT)</source>
        <translation>Numerieke kolommen (uT)</translation>
    </message>
    <message>
        <source>Static test (*.json);;All files (*)</source>
        <translation>Statische test (*.json);;Alle bestanden (*)</translation>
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
        <translation>%1 opnieuw vastleggen</translation>
    </message>
    <message>
        <source>Capture %1</source>
        <translation>%1 vastleggen</translation>
    </message>
    <message>
        <source>Delete %1</source>
        <translation>%1 verwijderen</translation>
    </message>
    <message>
        <source>Delete fingerprint</source>
        <translation>Vingerafdruk verwijderen</translation>
    </message>
    <message>
        <source>Edit note</source>
        <translation>Notitie bewerken</translation>
    </message>
    <message>
        <source>Record walk %1</source>
        <translation>Meetloop %1 opnemen</translation>
    </message>
</context>
<context>
    <name>lodestone::app::CalibrationCoverageView</name>
    <message>
        <source>Coverage: %1 of %2 sphere regions filled</source>
        <translation>Dekking: %1 van %2 bolgebieden gevuld</translation>
    </message>
    <message>
        <source>Coverage: %1 of %2 circle sectors filled</source>
        <translation>Dekking: %1 van %2 cirkelsectoren gevuld</translation>
    </message>
    <message>
        <source>longitude 0°</source>
        <translation>lengtegraad 0°</translation>
    </message>
    <message>
        <source>360°</source>
        <translation>360°</translation>
    </message>
    <message>
        <source>top row: field along +z&apos;, bottom: −z&apos;</source>
        <translation>bovenste rij: veld langs +z&apos;, onderste: −z&apos;</translation>
    </message>
</context>
<context>
    <name>lodestone::app::CalibrationLightsView</name>
    <message>
        <source>(good &lt; %1 %)</source>
        <translation>(goed &lt; %1 %)</translation>
    </message>
    <message>
        <source>Acceptable: all four metrics good</source>
        <translation>Acceptabel: alle vier de maten goed</translation>
    </message>
    <message>
        <source>Not acceptable yet</source>
        <translation>Nog niet acceptabel</translation>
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
        <translation>Kwaliteit</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Resultaat</translation>
    </message>
    <message>
        <source>Use the soft-iron matrix for compass headings only</source>
        <translation>De soft-iron-matrix alleen voor kompaskoersen gebruiken</translation>
    </message>
    <message>
        <source>Survey and localization data always get the hard-iron correction only: the building&apos;s soft-iron distortions are what localization measures.</source>
        <translation>Opmetings- en lokalisatiegegevens krijgen altijd alleen de hard-iron-correctie: de soft-iron-vervormingen van het gebouw zijn juist wat lokalisatie meet.</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Starten</translation>
    </message>
    <message>
        <source>Rotate</source>
        <translation>Draaien</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Controleren</translation>
    </message>
    <message>
        <source>Back to rotating</source>
        <translation>Terug naar draaien</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Opslaan</translation>
    </message>
    <message>
        <source>Send calibration</source>
        <translation>Kalibratie verzenden</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuleren</translation>
    </message>
    <message>
        <source>Sensor: %1 (%2)%3</source>
        <translation>Sensor: %1 (%2)%3</translation>
    </message>
    <message>
        <source>, calibrated</source>
        <translation>, gekalibreerd</translation>
    </message>
    <message>
        <source>, not calibrated</source>
        <translation>, niet gekalibreerd</translation>
    </message>
    <message>
        <source>No sensor connected.</source>
        <translation>Geen sensor verbonden.</translation>
    </message>
    <message>
        <source>Store this calibration in the device (MotionCal firmware)</source>
        <translation>Deze kalibratie in het apparaat opslaan (MotionCal-firmware)</translation>
    </message>
    <message>
        <source>Only MotionCal-firmware devices can store a calibration</source>
        <translation>Alleen apparaten met MotionCal-firmware kunnen een kalibratie opslaan</translation>
    </message>
    <message>
        <source>No fit yet: %1</source>
        <translation>Nog geen fit: %1</translation>
    </message>
    <message>
        <source>The fit appears here after rotating.</source>
        <translation>De fit verschijnt hier na het draaien.</translation>
    </message>
    <message>
        <source>unknown (rotation axis)</source>
        <translation>onbekend (draaiingsas)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Model:&lt;/b&gt; %1 (%2 samples)&lt;br&gt;&lt;i&gt;%3&lt;/i&gt;&lt;br&gt;</source>
        <translation>&lt;b&gt;Model:&lt;/b&gt; %1 (%2 samples)&lt;br&gt;&lt;i&gt;%3&lt;/i&gt;&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Offset (µT):&lt;/b&gt; x&apos; %1, y&apos; %2, z&apos; %3&lt;br&gt;</source>
        <translation>&lt;b&gt;Offset (µT):&lt;/b&gt; x&apos; %1, y&apos; %2, z&apos; %3&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Field:&lt;/b&gt; %1 µT&lt;br&gt;</source>
        <translation>&lt;b&gt;Veld:&lt;/b&gt; %1 µT&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Soft-iron matrix:&lt;/b&gt;&lt;br&gt;&lt;tt&gt;</source>
        <translation>&lt;b&gt;Soft-iron-matrix:&lt;/b&gt;&lt;br&gt;&lt;tt&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Residuals:&lt;/b&gt; RMS %1 µT (fit error %2 %)</source>
        <translation>&lt;b&gt;Residuen:&lt;/b&gt; RMS %1 µT (fitfout %2 %)</translation>
    </message>
    <message>
        <source>, max %1 µT</source>
        <translation>, max. %1 µT</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;b&gt;Not acceptable:&lt;/b&gt; %1</source>
        <translation>&lt;br&gt;&lt;b&gt;Niet acceptabel:&lt;/b&gt; %1</translation>
    </message>
    <message>
        <source>; </source>
        <translation>; </translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;b&gt;Saved&lt;/b&gt; to the project and this sensor&apos;s settings.</source>
        <translation>&lt;br&gt;&lt;b&gt;Opgeslagen&lt;/b&gt; in het project en in de instellingen van deze sensor.</translation>
    </message>
</context>
<context>
    <name>lodestone::app::CalibrationProjectionView</name>
    <message>
        <source>%1 – %2 plane</source>
        <translation>%1 – %2-vlak</translation>
    </message>
    <message>
        <source>%1 (µT)</source>
        <translation>%1 (µT)</translation>
    </message>
    <message>
        <source>after calibration</source>
        <translation>na kalibratie</translation>
    </message>
    <message>
        <source>before (raw)</source>
        <translation>vooraf (ruw)</translation>
    </message>
    <message>
        <source>raw samples</source>
        <translation>ruwe samples</translation>
    </message>
</context>
<context>
    <name>lodestone::app::ErrorCdfChart</name>
    <message>
        <source>Cumulative distribution of the localization error</source>
        <translation>Cumulatieve verdeling van de lokalisatiefout</translation>
    </message>
    <message>
        <source>Error [m]</source>
        <translation>Fout [m]</translation>
    </message>
    <message>
        <source>Test positions [%]</source>
        <translation>Testposities [%]</translation>
    </message>
</context>
<context>
    <name>lodestone::app::EvaluationPage</name>
    <message>
        <source>Localization accuracy (paper, Tables IX–X)</source>
        <translation>Lokalisatienauwkeurigheid (artikel, tabellen IX–X)</translation>
    </message>
    <message>
        <source>Field variation over the site (Tables VII–VIII)</source>
        <translation>Veldvariatie over de locatie (tabellen VII–VIII)</translation>
    </message>
    <message>
        <source>Leave one out</source>
        <translation>Eén weglaten</translation>
    </message>
    <message>
        <source>Include self (paper)</source>
        <translation>Zelf meenemen (artikel)</translation>
    </message>
    <message>
        <source>Leave one out: each test fingerprint is removed from the database it is located against.
Include self: it stays in, as in the paper&apos;s feasibility tests.</source>
        <translation>Eén weglaten: elke testvingerafdruk wordt verwijderd uit de database waartegen hij wordt gelokaliseerd.
Zelf meenemen: hij blijft erin, zoals in de haalbaarheidstests van het artikel.</translation>
    </message>
    <message>
        <source>Room known</source>
        <translation>Ruimte bekend</translation>
    </message>
    <message>
        <source>Compare only with fingerprints in the test position&apos;s room (Table X)</source>
        <translation>Alleen vergelijken met vingerafdrukken in de ruimte van de testpositie (tabel X)</translation>
    </message>
    <message>
        <source>Standard deviation of the measurement model&apos;s Gaussian kernel (paper, Sec. III-A: 2 µT)</source>
        <translation>Standaardafwijking van de Gaussische kern van het meetmodel (artikel, par. III-A: 2 µT)</translation>
    </message>
    <message>
        <source>Protocol:</source>
        <translation>Protocol:</translation>
    </message>
    <message>
        <source>σ:</source>
        <translation>σ:</translation>
    </message>
    <message>
        <source>%1 test positions; estimate: weighted mean of all fingerprint positions (paper, equation 8).</source>
        <translation>%1 testposities; schatting: gewogen gemiddelde van alle vingerafdrukposities (artikel, vergelijking 8).</translation>
    </message>
</context>
<context>
    <name>lodestone::app::FloorPlanPage</name>
    <message>
        <source>Move the mouse over the plan to read the field; drag to pan, wheel to zoom.</source>
        <translation>Beweeg de muis over de plattegrond om het veld af te lezen; slepen om te verschuiven, scrollwiel om te zoomen.</translation>
    </message>
    <message>
        <source>Cells</source>
        <translation>Cellen</translation>
    </message>
    <message>
        <source>Interpolated (IDW)</source>
        <translation>Geïnterpoleerd (IDW)</translation>
    </message>
    <message>
        <source>Auto range</source>
        <translation>Automatisch bereik</translation>
    </message>
    <message>
        <source>Off: a fixed colour scale, to compare sites or surveys</source>
        <translation>Uit: een vaste kleurschaal, om locaties of opmetingen te vergelijken</translation>
    </message>
    <message>
        <source>Reverse colours</source>
        <translation>Kleuren omkeren</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Passend</translation>
    </message>
    <message>
        <source>Show the whole site (or double-click the plan)</source>
        <translation>De hele locatie tonen (of dubbelklik op de plattegrond)</translation>
    </message>
    <message>
        <source>Component:</source>
        <translation>Component:</translation>
    </message>
    <message>
        <source>Map:</source>
        <translation>Kaart:</translation>
    </message>
    <message>
        <source>%1 of %2 cells changed by more than %3 %4</source>
        <translation>%1 van %2 cellen meer dan %3 %4 veranderd</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Punten</translation>
    </message>
    <message>
        <source>Mark where each fingerprint was measured</source>
        <translation>Markeren waar elke vingerafdruk is gemeten</translation>
    </message>
    <message>
        <source>Opacity of the field map over the plan</source>
        <translation>Ondoorzichtigheid van de veldkaart over de plattegrond</translation>
    </message>
    <message>
        <source>Show this survey minus another survey of the same site, per grid cell (paper, Figures 9–10)</source>
        <translation>Deze opmeting min een andere opmeting van dezelfde locatie tonen, per rastercel (artikel, figuren 9–10)</translation>
    </message>
    <message>
        <source>Cells whose change exceeds this are outlined in red</source>
        <translation>Cellen waarvan de verandering dit overschrijdt, krijgen een rode rand</translation>
    </message>
    <message>
        <source>Export PNG…</source>
        <translation>PNG exporteren…</translation>
    </message>
    <message>
        <source>Save the plan, the map, the legend and the scale bar as one image</source>
        <translation>De plattegrond, de kaart, de legenda en de schaalbalk als één afbeelding opslaan</translation>
    </message>
    <message>
        <source>Export heatmap</source>
        <translation>Heatmap exporteren</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG-afbeeldingen (*.png)</translation>
    </message>
    <message>
        <source>Cannot export the heatmap</source>
        <translation>Kan de heatmap niet exporteren</translation>
    </message>
    <message>
        <source>Map opacity:</source>
        <translation>Ondoorzichtigheid kaart:</translation>
    </message>
    <message>
        <source>Compare with:</source>
        <translation>Vergelijken met:</translation>
    </message>
    <message>
        <source>— (field map)</source>
        <translation>— (veldkaart)</translation>
    </message>
    <message>
        <source>Remove this obstacle</source>
        <translation>Dit obstakel verwijderen</translation>
    </message>
    <message>
        <source>Remove room %1</source>
        <translation>Ruimte %1 verwijderen</translation>
    </message>
    <message>
        <source>%1 minus %2</source>
        <translation>%1 min %2</translation>
    </message>
    <message>
        <source>difference per cell</source>
        <translation>verschil per cel</translation>
    </message>
    <message>
        <source>cell map</source>
        <translation>celkaart</translation>
    </message>
    <message>
        <source>interpolated (IDW)</source>
        <translation>geïnterpoleerd (IDW)</translation>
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
        <translation>Gaussisch proces</translation>
    </message>
    <message>
        <source>Gaussian process: uncertainty (sd)</source>
        <translation>Gaussisch proces: onzekerheid (sd)</translation>
    </message>
    <message>
        <source>Cells: each fingerprint fills its grid cell (paper, Figure 7).
Interpolated: inverse-distance weighting, never extrapolated past 2 m.
Gaussian process: the field predicted between the fingerprints, with its
uncertainty: the sd view shows where the map is weak and needs more cells.</source>
        <translation>Cellen: elke vingerafdruk vult zijn rastercel (artikel, figuur 7).
Geïnterpoleerd: weging naar omgekeerde afstand, nooit verder dan 2 m geëxtrapoleerd.
Gaussisch proces: het veld voorspeld tussen de vingerafdrukken, met zijn
onzekerheid: de sd-weergave toont waar de kaart zwak is en meer cellen nodig heeft.</translation>
    </message>
    <message numerus="yes">
        <source>%n changed region(s) circled: fingerprints the other survey&apos;s map does not explain (|z| &gt; %1)</source>
        <translation>
            <numerusform>%n veranderd gebied omcirkeld: vingerafdrukken die de kaart van de andere opname niet verklaart (|z| &gt; %1)</numerusform>
            <numerusform>%n veranderde gebieden omcirkeld: vingerafdrukken die de kaart van de andere opname niet verklaart (|z| &gt; %1)</numerusform>
        </translation>
    </message>
    <message>
        <source>difference of the Gaussian-process maps</source>
        <translation>verschil van de Gaussisch-proceskaarten</translation>
    </message>
    <message>
        <source>Gaussian-process uncertainty</source>
        <translation>onzekerheid van het Gaussisch proces</translation>
    </message>
    <message>
        <source>Gaussian-process map</source>
        <translation>Gaussisch-proceskaart</translation>
    </message>
    <message>
        <source> — sd of %1 = %2 %3</source>
        <translation> — sd van %1 = %2 %3</translation>
    </message>
    <message>
        <source>No other site of this project surveys this floor (their rooms or surveyed cells overlap by less than half), so there is nothing to compare with.</source>
        <translation>Geen andere locatie van dit project meet deze verdieping op (hun ruimten of opgemeten cellen overlappen voor minder dan de helft), dus er is niets om mee te vergelijken.</translation>
    </message>
</context>
<context>
    <name>lodestone::app::FloorPlanTools</name>
    <message>
        <source>Import plan…</source>
        <translation>Plattegrond importeren…</translation>
    </message>
    <message>
        <source>A PNG or JPEG image, or the first page of a PDF</source>
        <translation>Een PNG- of JPEG-afbeelding, of de eerste pagina van een PDF</translation>
    </message>
    <message>
        <source>A PNG or JPEG image (this build cannot read PDF: export the page as PNG)</source>
        <translation>Een PNG- of JPEG-afbeelding (deze build kan geen PDF lezen: exporteer de pagina als PNG)</translation>
    </message>
    <message>
        <source>Pan</source>
        <translation>Verschuiven</translation>
    </message>
    <message>
        <source>Drag to pan, wheel to zoom, double-click to fit</source>
        <translation>Slepen om te verschuiven, scrollwiel om te zoomen, dubbelklikken om passend te maken</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Schaal</translation>
    </message>
    <message>
        <source>Click both ends of a long known distance, then type it</source>
        <translation>Klik op beide uiteinden van een lange bekende afstand en typ die dan in</translation>
    </message>
    <message>
        <source>Origin</source>
        <translation>Oorsprong</translation>
    </message>
    <message>
        <source>Click the point that becomes x = 0, y = 0 (x right, y up)</source>
        <translation>Klik op het punt dat x = 0, y = 0 wordt (x naar rechts, y omhoog)</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Ruimte</translation>
    </message>
    <message>
        <source>Click the corners of a room; Finish (or click the first corner) closes it</source>
        <translation>Klik op de hoeken van een ruimte; Voltooien (of klikken op de eerste hoek) sluit haar</translation>
    </message>
    <message>
        <source>Obstacle</source>
        <translation>Obstakel</translation>
    </message>
    <message>
        <source>Click two opposite corners of a cabinet or wardrobe: its cells are not surveyed</source>
        <translation>Klik op twee tegenoverliggende hoeken van een kast: de cellen ervan worden niet opgemeten</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Ongedaan maken</translation>
    </message>
    <message>
        <source>Undo %1</source>
        <translation>Ongedaan maken: %1</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Opnieuw</translation>
    </message>
    <message>
        <source>Redo %1</source>
        <translation>Opnieuw: %1</translation>
    </message>
    <message>
        <source>Grid:</source>
        <translation>Raster:</translation>
    </message>
    <message>
        <source>1 m (paper)</source>
        <translation>1 m (artikel)</translation>
    </message>
    <message>
        <source>0.5 m (bedroom)</source>
        <translation>0,5 m (slaapkamer)</translation>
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
        <translation>Celgrootte van het opmetingsraster</translation>
    </message>
    <message>
        <source>Grid offset: where a cell corner lies, in site metres</source>
        <translation>Rasterverschuiving: waar een celhoek ligt, in locatiemeters</translation>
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
        <translation>verschuiving</translation>
    </message>
    <message>
        <source>Plan:</source>
        <translation>Plattegrond:</translation>
    </message>
    <message>
        <source>Opacity of the floor plan image</source>
        <translation>Ondoorzichtigheid van de plattegrondafbeelding</translation>
    </message>
    <message>
        <source>Distance:</source>
        <translation>Afstand:</translation>
    </message>
    <message>
        <source>Apply scale</source>
        <translation>Schaal toepassen</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Naam:</translation>
    </message>
    <message>
        <source>Finish room</source>
        <translation>Ruimte voltooien</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuleren</translation>
    </message>
    <message>
        <source>Drag to pan, wheel to zoom, double-click to fit.</source>
        <translation>Slepen om te verschuiven, scrollwiel om te zoomen, dubbelklikken om passend te maken.</translation>
    </message>
    <message>
        <source>Scale: click point %1 of 2 at the ends of a long wall or corridor.</source>
        <translation>Schaal: klik op punt %1 van 2 aan de uiteinden van een lange muur of gang.</translation>
    </message>
    <message>
        <source>Scale: type the measured distance and apply.</source>
        <translation>Schaal: typ de gemeten afstand in en pas toe.</translation>
    </message>
    <message>
        <source>Origin: click the point that becomes x = 0, y = 0.</source>
        <translation>Oorsprong: klik op het punt dat x = 0, y = 0 wordt.</translation>
    </message>
    <message numerus="yes">
        <source>Room: %n corner(s) placed; click the first corner or Finish to close.</source>
        <translation>
            <numerusform>Ruimte: %n hoek geplaatst; klik op de eerste hoek of op Voltooien om te sluiten.</numerusform>
            <numerusform>Ruimte: %n hoeken geplaatst; klik op de eerste hoek of op Voltooien om te sluiten.</numerusform>
        </translation>
    </message>
    <message>
        <source>Obstacle: click one corner.</source>
        <translation>Obstakel: klik op één hoek.</translation>
    </message>
    <message>
        <source>Obstacle: click the opposite corner.</source>
        <translation>Obstakel: klik op de tegenoverliggende hoek.</translation>
    </message>
    <message>
        <source>Click the two ends of the reference first.</source>
        <translation>Klik eerst op de twee uiteinden van de referentie.</translation>
    </message>
    <message>
        <source>The two points are less than a pixel apart.</source>
        <translation>De twee punten liggen minder dan een pixel uit elkaar.</translation>
    </message>
    <message>
        <source>%1 px → %2 m/px</source>
        <translation>%1 px → %2 m/px</translation>
    </message>
    <message>
        <source>under 5 m</source>
        <translation>onder 5 m</translation>
    </message>
    <message>
        <source>%1 % of the plan width</source>
        <translation>%1 % van de plattegrondbreedte</translation>
    </message>
    <message>
        <source> — short reference (%1): one pixel of click error is %2 % of the scale; use a long wall.</source>
        <translation> — korte referentie (%1): één pixel klikfout is %2 % van de schaal; gebruik een lange muur.</translation>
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
        <translation>Plattegrondschaal: %1 m/px (%2 px/m)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Scale not set&lt;/b&gt;: use Scale before drawing</source>
        <translation>&lt;b&gt;Schaal niet ingesteld&lt;/b&gt;: gebruik Schaal voordat u tekent</translation>
    </message>
    <message>
        <source>No plan image</source>
        <translation>Geen plattegrondafbeelding</translation>
    </message>
    <message>
        <source>Import floor plan</source>
        <translation>Plattegrond importeren</translation>
    </message>
    <message>
        <source>Floor %1</source>
        <translation>Verdieping %1</translation>
    </message>
    <message>
        <source>Add floor</source>
        <translation>Verdieping toevoegen</translation>
    </message>
    <message>
        <source>Name of the new floor:</source>
        <translation>Naam van de nieuwe verdieping:</translation>
    </message>
    <message>
        <source>Cannot add the floor</source>
        <translation>Kan de verdieping niet toevoegen</translation>
    </message>
    <message>
        <source>Floor “%1” was added and is now the current site. Import its floor plan image now?</source>
        <translation>Verdieping “%1” is toegevoegd en is nu de huidige locatie. Nu de plattegrondafbeelding importeren?</translation>
    </message>
    <message>
        <source>Add floor…</source>
        <translation>Verdieping toevoegen…</translation>
    </message>
    <message>
        <source>Add another floor (site) to the project, with its own plan and survey</source>
        <translation>Nog een verdieping (locatie) aan het project toevoegen, met een eigen plattegrond en opmeting</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>As</translation>
    </message>
    <message>
        <source>After the origin: click a point along the site&apos;s +x axis (a long wall); the axes turn, nothing moves on the plan</source>
        <translation>Na de oorsprong: klik op een punt langs de +x-as van de locatie (een lange muur); de assen draaien, niets verschuift op de plattegrond</translation>
    </message>
    <message>
        <source>Axis: click a point in the direction the site&apos;s +x axis runs from the origin.</source>
        <translation>As: klik op een punt in de richting waarin de +x-as van de locatie vanaf de oorsprong loopt.</translation>
    </message>
    <message>
        <source>Geo-reference…</source>
        <translation>Georeferentie…</translation>
    </message>
    <message>
        <source>Latitude and longitude of the site origin and the bearing of +y, for GIS exports</source>
        <translation>Breedte- en lengtegraad van de oorsprong van de locatie en de richting van +y, voor GIS-exports</translation>
    </message>
    <message>
        <source>type it</source>
        <translation>typ hem</translation>
    </message>
    <message>
        <source>Type the measured distance between the two points first.</source>
        <translation>Typ eerst de gemeten afstand tussen de twee punten.</translation>
    </message>
    <message>
        <source>Type the measured distance between the two points.</source>
        <translation>Typ de gemeten afstand tussen de twee punten.</translation>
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
        <translation>Georeferentie van %1</translation>
    </message>
    <message>
        <source>Place the site on the globe so GeoJSON and GeoPackage exports are in longitude and latitude (WGS 84). Give the latitude and longitude of the site origin (x = 0, y = 0) and the bearing of the site&apos;s +y axis, in degrees clockwise from north.</source>
        <translation>Plaats de locatie op de aardbol, zodat GeoJSON- en GeoPackage-exports in lengte- en breedtegraad (WGS 84) zijn. Geef de breedte- en lengtegraad van de oorsprong van de locatie (x = 0, y = 0) en de richting van de +y-as van de locatie, in graden met de klok mee vanaf het noorden.</translation>
    </message>
    <message>
        <source>Origin latitude:</source>
        <translation>Breedtegraad oorsprong:</translation>
    </message>
    <message>
        <source>Origin longitude:</source>
        <translation>Lengtegraad oorsprong:</translation>
    </message>
    <message>
        <source>Bearing of +y:</source>
        <translation>Richting van +y:</translation>
    </message>
    <message>
        <source>Remove geo-reference</source>
        <translation>Georeferentie verwijderen</translation>
    </message>
</context>
<context>
    <name>lodestone::app::Language</name>
    <message>
        <source>System default</source>
        <translation>Systeemstandaard</translation>
    </message>
</context>
<context>
    <name>lodestone::app::LocalizePage</name>
    <message>
        <source>log₁₀ posterior</source>
        <translation>log₁₀ a-posteriorikans</translation>
    </message>
    <message>
        <source>Posterior probability of each cell, log scale; cells below 10⁻¹⁰ are not drawn.</source>
        <translation>A-posteriorikans van elke cel, logaritmische schaal; cellen onder 10⁻¹⁰ worden niet getekend.</translation>
    </message>
    <message>
        <source>Active sensor: %1</source>
        <translation>Actieve sensor: %1</translation>
    </message>
    <message>
        <source>Active sensor (connect one on the Sensor page)</source>
        <translation>Actieve sensor (verbind er een op de pagina Sensor)</translation>
    </message>
    <message>
        <source>Simulator walking “%1” at 1 m/s</source>
        <translation>Simulator loopt “%1” met 1 m/s</translation>
    </message>
    <message>
        <source>Simulator standing at a clicked point</source>
        <translation>Simulator staat op een aangeklikt punt</translation>
    </message>
    <message>
        <source>Replay of “%1”</source>
        <translation>Afspelen van “%1”</translation>
    </message>
    <message>
        <source>Click the plan to place the simulated device.</source>
        <translation>Klik op de plattegrond om het gesimuleerde apparaat te plaatsen.</translation>
    </message>
    <message>
        <source>Drag to pan, wheel to zoom, double-click to fit.</source>
        <translation>Slepen om te verschuiven, scrollwiel om te zoomen, dubbelklikken om passend te maken.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Comparing %1.&lt;/b&gt; %2</source>
        <translation>&lt;b&gt;Vergelijkt %1.&lt;/b&gt; %2</translation>
    </message>
    <message>
        <source>Any room</source>
        <translation>Elke ruimte</translation>
    </message>
    <message>
        <source>No sensor is connected: connect one on the Sensor page first.</source>
        <translation>Er is geen sensor verbonden: verbind er eerst een op de pagina Sensor.</translation>
    </message>
    <message>
        <source>the simulator holds the device level at a fixed heading, facing +y as in the survey</source>
        <translation>de simulator houdt het apparaat waterpas met een vaste koers, gericht naar +y zoals bij de opmeting</translation>
    </message>
    <message>
        <source>you declared the device held level facing +y, as in the survey</source>
        <translation>u hebt aangegeven dat het apparaat waterpas wordt gehouden, gericht naar +y, zoals bij de opmeting</translation>
    </message>
    <message>
        <source>Restart</source>
        <translation>Opnieuw starten</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Starten</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Gestopt</translation>
    </message>
    <message>
        <source>Streaming from %1</source>
        <translation>Streamt vanaf %1</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Verbinden met %1…</translation>
    </message>
    <message>
        <source>%1 failed</source>
        <translation>%1 mislukt</translation>
    </message>
    <message>
        <source>Replay finished (%1)</source>
        <translation>Afspelen voltooid (%1)</translation>
    </message>
    <message>
        <source>Stopped (%1)</source>
        <translation>Gestopt (%1)</translation>
    </message>
    <message>
        <source>The simulator reads the demo house&apos;s synthetic field; a replay plays a recorded walk of this site back with its ground truth.</source>
        <translation>De simulator leest het synthetische veld van het demohuis; afspelen speelt een opgenomen meetloop van deze locatie af met de grondwaarheid.</translation>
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
        <translation>Samplefrequentie van de gesimuleerde magnetometer</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stoppen</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Passend</translation>
    </message>
    <message>
        <source>Show the whole site (or double-click the plan)</source>
        <translation>De hele locatie tonen (of dubbelklik op de plattegrond)</translation>
    </message>
    <message>
        <source>Source:</source>
        <translation>Bron:</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Snelheid:</translation>
    </message>
    <message>
        <source>Rate:</source>
        <translation>Frequentie:</translation>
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
        <translation>Standaardafwijking van het meetmodel (artikel, par. III-A: 2 µT)</translation>
    </message>
    <message>
        <source>Restrict the estimate to one room when it is known (paper, Table X)</source>
        <translation>De schatting tot één ruimte beperken als die bekend is (artikel, tabel X)</translation>
    </message>
    <message>
        <source>Orientation fixed as surveyed</source>
        <translation>Oriëntatie vast zoals opgemeten</translation>
    </message>
    <message>
        <source>The device is held level facing +y, as during the survey, so X&apos;, Y&apos;, Z&apos; can be compared directly.</source>
        <translation>Het apparaat wordt waterpas gehouden, gericht naar +y, zoals tijdens de opmeting, zodat X&apos;, Y&apos;, Z&apos; direct vergeleken kunnen worden.</translation>
    </message>
    <message>
        <source>Weighted mean</source>
        <translation>Gewogen gemiddelde</translation>
    </message>
    <message>
        <source>Best cell</source>
        <translation>Beste cel</translation>
    </message>
    <message>
        <source>Mean of %1 best</source>
        <translation>Gemiddelde van %1 beste</translation>
    </message>
    <message>
        <source>Weighted mean of all cells (paper, equation (8)); the most probable cell; or the weighted mean of the best cells. An ambiguous posterior pulls the weighted mean towards the middle of the site.</source>
        <translation>Gewogen gemiddelde van alle cellen (artikel, vergelijking (8)); de meest waarschijnlijke cel; of het gewogen gemiddelde van de beste cellen. Een dubbelzinnige a-posteriorikans trekt het gewogen gemiddelde naar het midden van de locatie.</translation>
    </message>
    <message>
        <source>Components:</source>
        <translation>Componenten:</translation>
    </message>
    <message>
        <source>Estimate:</source>
        <translation>Schatting:</translation>
    </message>
    <message>
        <source>σ:</source>
        <translation>σ:</translation>
    </message>
    <message>
        <source>Room:</source>
        <translation>Ruimte:</translation>
    </message>
    <message>
        <source>Each reading is located on its own (the paper&apos;s Algorithm 1). Many places share the same field, so on a moving device the estimate can sit between them; the ellipse shows how unsure it is. To follow a walk, use tracking (lodestone-cli track: a particle filter with the device&apos;s motion).</source>
        <translation>Elke meting wordt afzonderlijk gelokaliseerd (algoritme 1 van het artikel). Veel plaatsen hebben hetzelfde veld, dus op een bewegend apparaat kan de schatting tussen die plaatsen in liggen; de ellips toont hoe onzeker ze is. Gebruik tracking om een meetloop te volgen (lodestone-cli track: een deeltjesfilter met de beweging van het apparaat).</translation>
    </message>
</context>
<context>
    <name>lodestone::app::LocalizeReadout</name>
    <message>
        <source>Position:</source>
        <translation>Positie:</translation>
    </message>
    <message>
        <source>Best cell:</source>
        <translation>Beste cel:</translation>
    </message>
    <message>
        <source>95 % ellipse:</source>
        <translation>95 %-ellips:</translation>
    </message>
    <message>
        <source>Database:</source>
        <translation>Database:</translation>
    </message>
    <message>
        <source>The fingerprints of the current site; choose the site in the tool bar.</source>
        <translation>De vingerafdrukken van de huidige locatie; kies de locatie in de werkbalk.</translation>
    </message>
    <message>
        <source>Reading</source>
        <translation>Meetwaarde</translation>
    </message>
    <message>
        <source>Database</source>
        <translation>Database</translation>
    </message>
    <message>
        <source>Δ</source>
        <translation>Δ</translation>
    </message>
    <message>
        <source>The last reading and the best-matching cell of the database, in µT; the bold rows are the components being compared.</source>
        <translation>De laatste meetwaarde en de best overeenkomende cel van de database, in µT; de vetgedrukte rijen zijn de componenten die worden vergeleken.</translation>
    </message>
    <message>
        <source>Now:</source>
        <translation>Nu:</translation>
    </message>
    <message>
        <source>Mean:</source>
        <translation>Gemiddelde:</translation>
    </message>
    <message>
        <source>Samples:</source>
        <translation>Samples:</translation>
    </message>
    <message>
        <source>Rate:</source>
        <translation>Frequentie:</translation>
    </message>
    <message>
        <source>Cost:</source>
        <translation>Rekentijd:</translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation>Schatting</translation>
    </message>
    <message>
        <source>Reading vs database [µT]</source>
        <translation>Meetwaarde vs. database [µT]</translation>
    </message>
    <message>
        <source>Error to the true position</source>
        <translation>Fout ten opzichte van de werkelijke positie</translation>
    </message>
    <message>
        <source>Processing</source>
        <translation>Verwerking</translation>
    </message>
    <message>
        <source>estimate</source>
        <translation>schatting</translation>
    </message>
    <message>
        <source>recent estimates</source>
        <translation>recente schattingen</translation>
    </message>
    <message>
        <source>95 % uncertainty</source>
        <translation>95 %-onzekerheid</translation>
    </message>
    <message>
        <source>best cells</source>
        <translation>beste cellen</translation>
    </message>
    <message>
        <source>true position</source>
        <translation>werkelijke positie</translation>
    </message>
    <message>
        <source>true track</source>
        <translation>werkelijk spoor</translation>
    </message>
    <message numerus="yes">
        <source>%1, %n cell(s); comparing %2, σ %3 µT</source>
        <translation>
            <numerusform>%1, %n cel; vergelijkt %2, σ %3 µT</numerusform>
            <numerusform>%1, %n cellen; vergelijkt %2, σ %3 µT</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 (%2 not localized)</source>
        <translation>%1 (%2 niet gelokaliseerd)</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>%1 µs per sample</source>
        <translation>%1 µs per sample</translation>
    </message>
    <message>
        <source>Waiting for samples…</source>
        <translation>Wachten op samples…</translation>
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
        <translation>halve assen %1 × %2 m, %3°</translation>
    </message>
    <message numerus="yes">
        <source>%1 over %n sample(s)</source>
        <translation>
            <numerusform>%1 over %n sample</numerusform>
            <numerusform>%1 over %n samples</numerusform>
        </translation>
    </message>
    <message>
        <source>unknown: the source gives no true position</source>
        <translation>onbekend: de bron geeft geen werkelijke positie</translation>
    </message>
    <message>
        <source>⚠ Off the map: even the best match is %1 σ away. Outside the surveyed area, an uncalibrated sensor, or a changed room?</source>
        <translation>⚠ Buiten de kaart: zelfs de beste overeenkomst ligt %1 σ af. Buiten het opgemeten gebied, een ongekalibreerde sensor of een veranderde ruimte?</translation>
    </message>
    <message>
        <source>✓ The reading fits the map: best match within %1 σ.</source>
        <translation>✓ De meetwaarde past bij de kaart: beste overeenkomst binnen %1 σ.</translation>
    </message>
    <message>
        <source>⚠ Outside the map&apos;s band: F differs from the Gaussian-process map at the best match by %1 sd. Has the room changed since the survey, or does the sensor have an offset?</source>
        <translation>⚠ Buiten de band van de kaart: F wijkt bij de beste overeenkomst %1 sd af van de Gaussisch-proceskaart. Is de ruimte sinds de opname veranderd, of heeft de sensor een offset?</translation>
    </message>
</context>
<context>
    <name>lodestone::app::MainWindow</name>
    <message>
        <source>Site</source>
        <translation>Locatie</translation>
    </message>
    <message>
        <source>Site: </source>
        <translation>Locatie: </translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Kalibratie</translation>
    </message>
    <message>
        <source>Floor plan</source>
        <translation>Plattegrond</translation>
    </message>
    <message>
        <source>Survey</source>
        <translation>Opmeting</translation>
    </message>
    <message>
        <source>Evaluation</source>
        <translation>Evaluatie</translation>
    </message>
    <message>
        <source>Routes</source>
        <translation>Routes</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Rapport</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation>Statistiek</translation>
    </message>
    <message>
        <source>Localize</source>
        <translation>Lokaliseren</translation>
    </message>
    <message>
        <source>SLAM</source>
        <translation>SLAM</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Bestand</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Openen…</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Opslaan &amp;als…</translation>
    </message>
    <message>
        <source>This build of Lodestone cannot read or write project files.</source>
        <translation>Deze build van Lodestone kan geen projectbestanden lezen of schrijven.</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Afsluiten</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>In&amp;stellingen</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Taal</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Taal</translation>
    </message>
    <message>
        <source>Lodestone will use %1 the next time it starts.</source>
        <translation>Lodestone gebruikt %1 bij de volgende start.</translation>
    </message>
    <message>
        <source>Cannot open project</source>
        <translation>Kan project niet openen</translation>
    </message>
    <message>
        <source>Open project</source>
        <translation>Project openen</translation>
    </message>
    <message>
        <source>Save project as</source>
        <translation>Project opslaan als</translation>
    </message>
    <message>
        <source>Cannot save project</source>
        <translation>Kan project niet opslaan</translation>
    </message>
    <message>
        <source>%1 — Lodestone</source>
        <translation>%1 — Lodestone</translation>
    </message>
    <message>
        <source>No site</source>
        <translation>Geen locatie</translation>
    </message>
    <message>
        <source>Site %1 — 1 fingerprint</source>
        <translation>Locatie %1 — 1 vingerafdruk</translation>
    </message>
    <message>
        <source>Site %1 — %2 fingerprints</source>
        <translation>Locatie %1 — %2 vingerafdrukken</translation>
    </message>
    <message>
        <source>&amp;Export database…</source>
        <translation>Database &amp;exporteren…</translation>
    </message>
    <message>
        <source>Write the current site&apos;s fingerprints as CSV, JSON, GeoJSON or GeoPackage</source>
        <translation>De vingerafdrukken van de huidige locatie schrijven als CSV, JSON, GeoJSON of GeoPackage</translation>
    </message>
    <message>
        <source>Cannot export the database</source>
        <translation>Kan de database niet exporteren</translation>
    </message>
    <message>
        <source>The project has no site.</source>
        <translation>Het project heeft geen locatie.</translation>
    </message>
    <message>
        <source>Export database</source>
        <translation>Database exporteren</translation>
    </message>
    <message>
        <source>Database exported</source>
        <translation>Database geëxporteerd</translation>
    </message>
</context>
<context>
    <name>lodestone::app::ReportPage</name>
    <message>
        <source>Leave one out</source>
        <translation>Eén weglaten</translation>
    </message>
    <message>
        <source>Include self (paper)</source>
        <translation>Zelf meenemen (artikel)</translation>
    </message>
    <message>
        <source>Tables IX and X: whether each test fingerprint is left out of the database it is located against</source>
        <translation>Tabellen IX en X: of elke testvingerafdruk wordt weggelaten uit de database waartegen hij wordt gelokaliseerd</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>every sample</source>
        <translation>elke sample</translation>
    </message>
    <message>
        <source>Table XI: one route point per interval</source>
        <translation>Tabel XI: één routepunt per interval</translation>
    </message>
    <message>
        <source>Update report</source>
        <translation>Rapport bijwerken</translation>
    </message>
    <message>
        <source>Export PDF…</source>
        <translation>PDF exporteren…</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>CSV exporteren…</translation>
    </message>
    <message>
        <source>Protocol:</source>
        <translation>Protocol:</translation>
    </message>
    <message>
        <source>σ:</source>
        <translation>σ:</translation>
    </message>
    <message>
        <source>Route points:</source>
        <translation>Routepunten:</translation>
    </message>
    <message>
        <source>Error CDF of:</source>
        <translation>Fout-CDF van:</translation>
    </message>
    <message>
        <source>Evaluating %1…</source>
        <translation>%1 wordt geëvalueerd…</translation>
    </message>
    <message>
        <source>The project or a setting changed: press Update report.</source>
        <translation>Het project of een instelling is gewijzigd: druk op Rapport bijwerken.</translation>
    </message>
    <message numerus="yes">
        <source>Report of %n site(s)</source>
        <translation>
            <numerusform>Rapport van %n locatie</numerusform>
            <numerusform>Rapport van %n locaties</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source> and %n route(s).</source>
        <translation>
            <numerusform> en %n route.</numerusform>
            <numerusform> en %n routes.</numerusform>
        </translation>
    </message>
    <message>
        <source>Wrote %1.</source>
        <translation>%1 geschreven.</translation>
    </message>
    <message>
        <source>Wrote %1 and %2.</source>
        <translation>%1 en %2 geschreven.</translation>
    </message>
    <message>
        <source>Export report as PDF</source>
        <translation>Rapport als PDF exporteren</translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation>PDF-bestanden (*.pdf)</translation>
    </message>
    <message>
        <source>Cannot export the report</source>
        <translation>Kan het rapport niet exporteren</translation>
    </message>
    <message>
        <source>Export report tables as CSV</source>
        <translation>Rapporttabellen als CSV exporteren</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-bestanden (*.csv)</translation>
    </message>
</context>
<context>
    <name>lodestone::app::RoutesPage</name>
    <message>
        <source>route</source>
        <translation>route</translation>
    </message>
    <message>
        <source>fingerprint at the same position</source>
        <translation>vingerafdruk op dezelfde positie</translation>
    </message>
    <message>
        <source>Distance along the route [m]</source>
        <translation>Afstand langs de route [m]</translation>
    </message>
    <message>
        <source>Standard deviation of the measurement model&apos;s Gaussian kernel (paper, Sec. III-A: 2 µT)</source>
        <translation>Standaardafwijking van de Gaussische kern van het meetmodel (artikel, par. III-A: 2 µT)</translation>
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
        <translation>Kaart toont:</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#143cdc&apos;&gt;━ true route&lt;/span&gt; &amp;nbsp; &lt;span style=&apos;color:#00a028&apos;&gt;━ estimated route&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#143cdc&apos;&gt;━ werkelijke route&lt;/span&gt; &amp;nbsp; &lt;span style=&apos;color:#00a028&apos;&gt;━ geschatte route&lt;/span&gt;</translation>
    </message>
    <message>
        <source>Component:</source>
        <translation>Component:</translation>
    </message>
    <message>
        <source>Route estimation (paper, Table XI)</source>
        <translation>Routeschatting (artikel, tabel XI)</translation>
    </message>
    <message>
        <source>Field along the route and in the fingerprint map (Figure 15)</source>
        <translation>Veld langs de route en in de vingerafdrukkaart (figuur 15)</translation>
    </message>
    <message>
        <source>True and estimated route (Figure 16)</source>
        <translation>Werkelijke en geschatte route (figuur 16)</translation>
    </message>
    <message>
        <source>room known, %1</source>
        <translation>ruimte bekend, %1</translation>
    </message>
    <message>
        <source>global, %1</source>
        <translation>globaal, %1</translation>
    </message>
    <message>
        <source>%1 [%2]</source>
        <translation>%1 [%2]</translation>
    </message>
    <message>
        <source>%1 along the route</source>
        <translation>%1 langs de route</translation>
    </message>
    <message>
        <source>No route point lies within %1 m of a fingerprint.</source>
        <translation>Geen enkel routepunt ligt binnen %1 m van een vingerafdruk.</translation>
    </message>
    <message>
        <source>The route has no %1 readings.</source>
        <translation>De route heeft geen %1-meetwaarden.</translation>
    </message>
    <message>
        <source>Correlation of %1: r = %2. Mean over X&apos;, Y&apos;, Z&apos;: %3 (the paper: 0.93). %4 route points matched to the fingerprint within %5 m, %6 farther left out.</source>
        <translation>Correlatie van %1: r = %2. Gemiddelde over X&apos;, Y&apos;, Z&apos;: %3 (het artikel: 0,93). %4 routepunten gekoppeld aan de vingerafdruk binnen %5 m, %6 verder weg weggelaten.</translation>
    </message>
</context>
<context>
    <name>lodestone::app::SensorConnectPanel</name>
    <message>
        <source>Serial port (USB)</source>
        <translation>Seriële poort (USB)</translation>
    </message>
    <message>
        <source>Bluetooth classic (SPP)</source>
        <translation>Bluetooth classic (SPP)</translation>
    </message>
    <message>
        <source>Bluetooth Low Energy</source>
        <translation>Bluetooth Low Energy</translation>
    </message>
    <message>
        <source>Replay a recording</source>
        <translation>Een opname afspelen</translation>
    </message>
    <message>
        <source>Simulator (demo house)</source>
        <translation>Simulator (demohuis)</translation>
    </message>
    <message>
        <source>The source as lodestone-cli --source takes it; you may edit it before connecting.</source>
        <translation>De bron zoals lodestone-cli --source die aanneemt; u kunt hem vóór het verbinden bewerken.</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Verbinding verbreken</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Bron</translation>
    </message>
    <message>
        <source>Source URI</source>
        <translation>Bron-URI</translation>
    </message>
    <message>
        <source>Choose a device first.</source>
        <translation>Kies eerst een apparaat.</translation>
    </message>
    <message>
        <source>Pick a listed port or type any device path, e.g. /dev/pts/3.</source>
        <translation>Kies een vermelde poort of typ een willekeurig apparaatpad, bijv. /dev/pts/3.</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Vernieuwen</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Poort</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>Baud</translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation>Protocol</translation>
    </message>
    <message>
        <source>Scan</source>
        <translation>Zoeken</translation>
    </message>
    <message>
        <source>Looks for Bluetooth devices for %1 s.</source>
        <translation>Zoekt %1 s naar Bluetooth-apparaten.</translation>
    </message>
    <message>
        <source>devices found:</source>
        <translation>gevonden apparaten:</translation>
    </message>
    <message>
        <source>Address</source>
        <translation>Adres</translation>
    </message>
    <message>
        <source>Nordic Thingy:52 (motion service)</source>
        <translation>Nordic Thingy:52 (motion-service)</translation>
    </message>
    <message>
        <source>Nordic UART (text lines)</source>
        <translation>Nordic UART (tekstregels)</translation>
    </message>
    <message>
        <source>Profile</source>
        <translation>Profiel</translation>
    </message>
    <message>
        <source>a raw log or walk CSV</source>
        <translation>een ruw logboek of meetloop-CSV</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Bladeren…</translation>
    </message>
    <message>
        <source>real time</source>
        <translation>realtime</translation>
    </message>
    <message>
        <source>4 × faster</source>
        <translation>4 × sneller</translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation>zo snel mogelijk</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Bestand</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Snelheid</translation>
    </message>
    <message>
        <source>Recordings (*.log *.csv *.txt);;All files (*)</source>
        <translation>Opnamen (*.log *.csv *.txt);;Alle bestanden (*)</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>Frequentie</translation>
    </message>
    <message>
        <source>Noise (σ)</source>
        <translation>Ruis (σ)</translation>
    </message>
    <message>
        <source>A still sensor in the demo house&apos;s field.</source>
        <translation>Een stilliggende sensor in het veld van het demohuis.</translation>
    </message>
    <message numerus="yes">
        <source>Bluetooth scan finished: %n device(s).</source>
        <translation>
            <numerusform>Bluetooth-zoekactie voltooid: %n apparaat.</numerusform>
            <numerusform>Bluetooth-zoekactie voltooid: %n apparaten.</numerusform>
        </translation>
    </message>
    <message>
        <source>Scanning for Bluetooth devices…</source>
        <translation>Zoeken naar Bluetooth-apparaten…</translation>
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
        <translation>Statische test</translation>
    </message>
    <message>
        <source>Interference test</source>
        <translation>Storingstest</translation>
    </message>
    <message>
        <source>Static test done: %1 samples.</source>
        <translation>Statische test voltooid: %1 samples.</translation>
    </message>
    <message>
        <source> samples</source>
        <translation> samples</translation>
    </message>
    <message>
        <source>what is tested, e.g. “desk, no hand contact”</source>
        <translation>wat er getest wordt, bijv. “bureau, geen handcontact”</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Starten</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuleren</translation>
    </message>
    <message>
        <source>%v / %m samples</source>
        <translation>%v / %m samples</translation>
    </message>
    <message>
        <source>N:</source>
        <translation>N:</translation>
    </message>
    <message>
        <source>Hold the sensor still, away from metal and electronics, during the test.</source>
        <translation>Houd de sensor tijdens de test stil, uit de buurt van metaal en elektronica.</translation>
    </message>
    <message>
        <source>Use as reference</source>
        <translation>Als referentie gebruiken</translation>
    </message>
    <message>
        <source>Compare the next run with this one (Table V: reference ÷ run × 100 %).</source>
        <translation>De volgende run met deze vergelijken (tabel V: referentie ÷ run × 100 %).</translation>
    </message>
    <message>
        <source>Load reference…</source>
        <translation>Referentie laden…</translation>
    </message>
    <message>
        <source>Clear reference</source>
        <translation>Referentie wissen</translation>
    </message>
    <message>
        <source>Save result…</source>
        <translation>Resultaat opslaan…</translation>
    </message>
    <message>
        <source>This run is now the reference; run the test again to compare.</source>
        <translation>Deze run is nu de referentie; voer de test opnieuw uit om te vergelijken.</translation>
    </message>
    <message>
        <source>Load a static test</source>
        <translation>Een statische test laden</translation>
    </message>
    <message>
        <source>Save the static test</source>
        <translation>De statische test opslaan</translation>
    </message>
    <message>
        <source>An event ends when the deviation falls below threshold − hysteresis.</source>
        <translation>Een gebeurtenis eindigt wanneer de afwijking onder drempel − hysterese daalt.</translation>
    </message>
    <message>
        <source>vector |B − B₀|</source>
        <translation>vector |B − B₀|</translation>
    </message>
    <message>
        <source>total intensity |F − F₀|</source>
        <translation>totale intensiteit |F − F₀|</translation>
    </message>
    <message>
        <source>Baseline</source>
        <translation>Nulmeting</translation>
    </message>
    <message>
        <source>Threshold</source>
        <translation>Drempel</translation>
    </message>
    <message>
        <source>Hysteresis</source>
        <translation>Hysterese</translation>
    </message>
    <message>
        <source>Deviation of</source>
        <translation>Afwijking van</translation>
    </message>
    <message>
        <source>Take baseline and watch</source>
        <translation>Nulmeting doen en bewaken</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stoppen</translation>
    </message>
    <message>
        <source>Save report…</source>
        <translation>Rapport opslaan…</translation>
    </message>
    <message>
        <source> cm/s</source>
        <translation> cm/s</translation>
    </message>
    <message>
        <source>Table VI: the object&apos;s approach speed, for the range at which it started to interfere.</source>
        <translation>Tabel VI: de naderingssnelheid van het object, voor de afstand waarop het begon te storen.</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>When the object reached the sensor, in seconds after the baseline.</source>
        <translation>Wanneer het object de sensor bereikte, in seconden na de nulmeting.</translation>
    </message>
    <message>
        <source>Approach</source>
        <translation>Nadering</translation>
    </message>
    <message>
        <source>contact at</source>
        <translation>contact op</translation>
    </message>
    <message>
        <source>Save the interference report</source>
        <translation>Het storingsrapport opslaan</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>%1 opgeslagen.</translation>
    </message>
    <message>
        <source>Static test running: keep the sensor still.</source>
        <translation>Statische test loopt: houd de sensor stil.</translation>
    </message>
    <message>
        <source>Cannot save the static test: %1</source>
        <translation>Kan de statische test niet opslaan: %1</translation>
    </message>
    <message>
        <source>Saved the static test to %1.</source>
        <translation>Statische test opgeslagen in %1.</translation>
    </message>
    <message>
        <source>Cannot load the static test: %1</source>
        <translation>Kan de statische test niet laden: %1</translation>
    </message>
    <message>
        <source>Reference loaded: %1.</source>
        <translation>Referentie geladen: %1.</translation>
    </message>
    <message>
        <source>Taking the baseline: keep objects away from the sensor.</source>
        <translation>Nulmeting wordt gedaan: houd objecten uit de buurt van de sensor.</translation>
    </message>
    <message>
        <source>Restart</source>
        <translation>Opnieuw starten</translation>
    </message>
    <message>
        <source>Reference: %1 (%2 samples). Δ columns as the paper&apos;s Table V: reference ÷ this run × 100 %.</source>
        <translation>Referentie: %1 (%2 samples). Δ-kolommen zoals tabel V van het artikel: referentie ÷ deze run × 100 %.</translation>
    </message>
    <message>
        <source>No reference: use a run or load a saved one to compare two runs or two sensors.</source>
        <translation>Geen referentie: gebruik een run of laad een opgeslagen run om twee runs of twee sensoren te vergelijken.</translation>
    </message>
    <message>
        <source>Not running</source>
        <translation>Niet actief</translation>
    </message>
    <message>
        <source>Take a baseline with the sensor still, then bring the object closer.</source>
        <translation>Doe een nulmeting met de sensor stil en breng dan het object dichterbij.</translation>
    </message>
    <message>
        <source>Baseline %1 %</source>
        <translation>Nulmeting %1 %</translation>
    </message>
    <message>
        <source>Keep objects away from the sensor.</source>
        <translation>Houd objecten uit de buurt van de sensor.</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Vrij</translation>
    </message>
    <message>
        <source>Stopped (clear)</source>
        <translation>Gestopt (vrij)</translation>
    </message>
    <message>
        <source>Interference</source>
        <translation>Storing</translation>
    </message>
    <message>
        <source>Stopped (interference)</source>
        <translation>Gestopt (storing)</translation>
    </message>
    <message>
        <source>Deviation %1 %2 (max %3 %2); baseline F %4 ± %5 %2</source>
        <translation>Afwijking %1 %2 (max. %3 %2); nulmeting F %4 ± %5 %2</translation>
    </message>
    <message>
        <source>range ≈ %1 cm</source>
        <translation>afstand ≈ %1 cm</translation>
    </message>
    <message>
        <source>range: needs an event, a speed and a contact time</source>
        <translation>afstand: vereist een gebeurtenis, een snelheid en een contacttijd</translation>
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
        <translation>X′, Y′, Z′ (sensorframe)</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>tijd (s)</translation>
    </message>
    <message>
        <source>field (%1)</source>
        <translation>veld (%1)</translation>
    </message>
    <message>
        <source>F, total intensity</source>
        <translation>F, totale intensiteit</translation>
    </message>
    <message>
        <source>F (%1)</source>
        <translation>F (%1)</translation>
    </message>
    <message>
        <source>Y′ against X′</source>
        <translation>Y′ tegen X′</translation>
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
        <translation>Draai de sensor plat op de tafel: zonder hard-iron-offset liggen de punten op een cirkel rond de oorsprong.</translation>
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
        <translation>Statistiek</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>Live</translation>
    </message>
    <message>
        <source>Diagnostics (paper, Sec. II-A)</source>
        <translation>Diagnose (artikel, par. II-A)</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>Kan %1 niet openen: %2</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>%1 wordt geopend…</translation>
    </message>
    <message>
        <source>Streaming from %1.</source>
        <translation>Streamt vanaf %1.</translation>
    </message>
    <message>
        <source>Disconnected.</source>
        <translation>Verbinding verbroken.</translation>
    </message>
    <message>
        <source>No sensor connected</source>
        <translation>Geen sensor verbonden</translation>
    </message>
    <message>
        <source>Streaming</source>
        <translation>Streamt</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>Verbinden…</translation>
    </message>
    <message>
        <source>Disconnected</source>
        <translation>Verbinding verbroken</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Fout</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>Opening</source>
        <translation>Openen</translation>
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
        <translation>Alleen odometrie</translation>
    </message>
    <message>
        <source>RatSLAM experience map</source>
        <translation>RatSLAM-ervaringskaart</translation>
    </message>
    <message>
        <source>odometry only</source>
        <translation>alleen odometrie</translation>
    </message>
    <message>
        <source>RatSLAM path</source>
        <translation>RatSLAM-pad</translation>
    </message>
    <message>
        <source>link</source>
        <translation>verbinding</translation>
    </message>
    <message>
        <source>experience</source>
        <translation>ervaring</translation>
    </message>
    <message>
        <source>current experience</source>
        <translation>huidige ervaring</translation>
    </message>
    <message>
        <source>ground truth (rigidly aligned)</source>
        <translation>grondwaarheid (star uitgelijnd)</translation>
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
        <translation>overeenkomst of nieuw</translation>
    </message>
    <message>
        <source>false match (&gt; 1 m apart)</source>
        <translation>valse overeenkomst (&gt; 1 m uit elkaar)</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>tijd (s)</translation>
    </message>
    <message>
        <source>false match (&gt; 1 m apart): %1</source>
        <translation>valse overeenkomst (&gt; 1 m uit elkaar): %1</translation>
    </message>
    <message>
        <source>false matches: no ground truth</source>
        <translation>valse overeenkomsten: geen grondwaarheid</translation>
    </message>
</context>
<context>
    <name>lodestone::app::SlamPage</name>
    <message>
        <source>Input</source>
        <translation>Invoer</translation>
    </message>
    <message>
        <source>What RatSLAM runs on: the simulated robot in the demo house, a walk of the current site, or a walk CSV file.</source>
        <translation>Waarop RatSLAM draait: de gesimuleerde robot in het demohuis, een meetloop van de huidige locatie of een meetloop-CSV-bestand.</translation>
    </message>
    <message>
        <source>Odometry</source>
        <translation>Odometrie</translation>
    </message>
    <message>
        <source>wheel v, w columns</source>
        <translation>wiel-v, w-kolommen</translation>
    </message>
    <message>
        <source>pedestrian dead reckoning</source>
        <translation>gegist bestek voor voetgangers</translation>
    </message>
    <message>
        <source>ground truth + noise (simulated)</source>
        <translation>grondwaarheid + ruis (gesimuleerd)</translation>
    </message>
    <message>
        <source>Odometry of a replayed walk: its v, w columns, steps detected on its accelerometer, or simulated from its ground truth with the Kok-Solin noise and bias model (labelled as simulated in every export).</source>
        <translation>Odometrie van een afgespeelde meetloop: de v, w-kolommen, stappen gedetecteerd op de accelerometer, of gesimuleerd uit de grondwaarheid met het ruis- en biasmodel van Kok-Solin (in elke export als gesimuleerd gelabeld).</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Uitvoering</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Starten</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pauzeren</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Stap</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Resetten</translation>
    </message>
    <message>
        <source>Run one step (one sample) of RatSLAM.</source>
        <translation>Eén stap (één sample) van RatSLAM uitvoeren.</translation>
    </message>
    <message>
        <source>Back to step 0 with the parameters shown.</source>
        <translation>Terug naar stap 0 met de getoonde parameters.</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Snelheid</translation>
    </message>
    <message>
        <source>real time</source>
        <translation>realtime</translation>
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
        <translation>zo snel mogelijk</translation>
    </message>
    <message>
        <source>Export run…</source>
        <translation>Run exporteren…</translation>
    </message>
    <message>
        <source>Write the experience map (JSON, CSV), trajectories, template and experience ids over time, the parameters and the summary into a folder.</source>
        <translation>De ervaringskaart (JSON, CSV), trajecten, sjabloon- en ervarings-id&apos;s in de tijd, de parameters en de samenvatting naar een map schrijven.</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameters</translation>
    </message>
    <message>
        <source>Changed parameters apply at Reset.</source>
        <translation>Gewijzigde parameters gelden na Resetten.</translation>
    </message>
    <message>
        <source>View templates over time</source>
        <translation>Beeldsjablonen in de tijd</translation>
    </message>
    <message>
        <source>template id</source>
        <translation>sjabloon-id</translation>
    </message>
    <message>
        <source>Experiences over time</source>
        <translation>Ervaringen in de tijd</translation>
    </message>
    <message>
        <source>experience id</source>
        <translation>ervarings-id</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Toestand</translation>
    </message>
    <message>
        <source>Pose cell activity summed over heading (x right, y up; wraps on both axes).</source>
        <translation>Posecelactiviteit opgeteld over de koers (x naar rechts, y omhoog; loopt rond op beide assen).</translation>
    </message>
    <message>
        <source>Pose cells (x-y, summed over θ)</source>
        <translation>Posecellen (x-y, opgeteld over θ)</translation>
    </message>
    <message>
        <source>Parameters not accepted: %1</source>
        <translation>Parameters niet geaccepteerd: %1</translation>
    </message>
    <message>
        <source>Demo robot: 4 laps of the house</source>
        <translation>Demorobot: 4 rondes door het huis</translation>
    </message>
    <message>
        <source>Demo robot, paper %1</source>
        <translation>Demorobot, artikel %1</translation>
    </message>
    <message>
        <source>Walk: %1</source>
        <translation>Meetloop: %1</translation>
    </message>
    <message>
        <source>Walk CSV file…</source>
        <translation>Meetloop-CSV-bestand…</translation>
    </message>
    <message>
        <source>Live sensor (unavailable)</source>
        <translation>Live sensor (niet beschikbaar)</translation>
    </message>
    <message>
        <source>Open walk CSV</source>
        <translation>Meetloop-CSV openen</translation>
    </message>
    <message>
        <source>Walk CSV (*.csv)</source>
        <translation>Meetloop-CSV (*.csv)</translation>
    </message>
    <message>
        <source>4 laps through the house</source>
        <translation>4 rondes door het huis</translation>
    </message>
    <message>
        <source>Demo robot: %1 at 0.5 m/s, 5 Hz; wheel odometry with noise and a gyro that over-reads turns by 5 %. Ground truth known.</source>
        <translation>Demorobot: %1 met 0,5 m/s, 5 Hz; wielodometrie met ruis en een gyroscoop die bochten 5 % te groot meet. Grondwaarheid bekend.</translation>
    </message>
    <message>
        <source>%1: %2 samples, odometry %3%4</source>
        <translation>%1: %2 samples, odometrie %3%4</translation>
    </message>
    <message>
        <source>Walk CSV: %1 (choose again to open another)</source>
        <translation>Meetloop-CSV: %1 (kies opnieuw om een ander te openen)</translation>
    </message>
    <message>
        <source>Exported the run (map, trajectories, matches, parameters, summary) to %1</source>
        <translation>De run (kaart, trajecten, overeenkomsten, parameters, samenvatting) is geëxporteerd naar %1</translation>
    </message>
    <message>
        <source>Export RatSLAM run to folder</source>
        <translation>RatSLAM-run naar map exporteren</translation>
    </message>
    <message>
        <source>Restart</source>
        <translation>Opnieuw starten</translation>
    </message>
    <message>
        <source>step %1 of %2
templates %3
experiences %4
links %5
loop closures %6</source>
        <translation>stap %1 van %2
sjablonen %3
ervaringen %4
verbindingen %5
lussluitingen %6</translation>
    </message>
    <message>
        <source>
false matches %1 %
ATE odometry %2 m
ATE RatSLAM %3 m</source>
        <translation>
valse overeenkomsten %1 %
ATE odometrie %2 m
ATE RatSLAM %3 m</translation>
    </message>
    <message>
        <source>
no ground truth:
no trajectory error</source>
        <translation>
geen grondwaarheid:
geen trajectfout</translation>
    </message>
    <message>
        <source>
%1 steps moved &gt; 1 cell</source>
        <translation>
%1 stappen &gt; 1 cel verplaatst</translation>
    </message>
</context>
<context>
    <name>lodestone::app::SlamParamsPanel</name>
    <message>
        <source>&lt;b&gt;Table XII&lt;/b&gt; (paper defaults)</source>
        <translation>&lt;b&gt;Tabel XII&lt;/b&gt; (standaardwaarden artikel)</translation>
    </message>
    <message>
        <source>Match threshold</source>
        <translation>Overeenkomstdrempel</translation>
    </message>
    <message>
        <source>Local view: a new view template is made when the best match weight (product of Gaussian kernels over the field components) is below this. Paper: 0.5.</source>
        <translation>Lokaal beeld: er wordt een nieuw beeldsjabloon gemaakt als het beste overeenkomstgewicht (product van Gaussische kernen over de veldcomponenten) hieronder ligt. Artikel: 0,5.</translation>
    </message>
    <message>
        <source>Recency (samples)</source>
        <translation>Recentheid (samples)</translation>
    </message>
    <message>
        <source>Templates created within this many samples are not match candidates, so the reading just taken does not match itself (40 samples = 8 s at 5 Hz). Paper: 40.</source>
        <translation>Sjablonen die binnen zoveel samples zijn gemaakt, zijn geen kandidaat voor een overeenkomst, zodat de zojuist genomen meetwaarde niet met zichzelf overeenkomt (40 samples = 8 s bij 5 Hz). Artikel: 40.</translation>
    </message>
    <message>
        <source>Pose cells x-y</source>
        <translation>Posecellen x-y</translation>
    </message>
    <message>
        <source>Number of pose cells along x and along y; the network wraps, so the space covered is this times the cell size. Paper: 37.</source>
        <translation>Aantal posecellen langs x en langs y; het netwerk loopt rond, dus de bestreken ruimte is dit maal de celgrootte. Artikel: 37.</translation>
    </message>
    <message>
        <source>Injection energy</source>
        <translation>Injectie-energie</translation>
    </message>
    <message>
        <source>Energy a matched view template injects at the pose cells it was remembered with; larger values snap the packet faster but also to false matches. Paper: 0.03.</source>
        <translation>Energie die een overeenkomend beeldsjabloon injecteert in de posecellen waarmee het is onthouden; grotere waarden trekken het pakket sneller bij, maar ook naar valse overeenkomsten. Artikel: 0,03.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Local view&lt;/b&gt;</source>
        <translation>&lt;b&gt;Lokaal beeld&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Kernel sigma (µT)</source>
        <translation>Kern-sigma (µT)</translation>
    </message>
    <message>
        <source>Standard deviation of the Gaussian kernel comparing a reading with a template, per component. Paper: 0.67 µT.</source>
        <translation>Standaardafwijking van de Gaussische kern die een meetwaarde met een sjabloon vergelijkt, per component. Artikel: 0,67 µT.</translation>
    </message>
    <message>
        <source>X&apos;, Y&apos;, Z&apos; (paper)</source>
        <translation>X&apos;, Y&apos;, Z&apos; (artikel)</translation>
    </message>
    <message>
        <source>H, Z (heading-invariant)</source>
        <translation>H, Z (koersonafhankelijk)</translation>
    </message>
    <message>
        <source>F, H, Z (heading-invariant)</source>
        <translation>F, H, Z (koersonafhankelijk)</translation>
    </message>
    <message>
        <source>F only</source>
        <translation>Alleen F</translation>
    </message>
    <message>
        <source>What a template holds: the sensor-frame components of the paper&apos;s eq. (7), or the tilt-compensated horizontal and vertical intensities, which do not change with the device&apos;s heading (hand-held devices).</source>
        <translation>Wat een sjabloon bevat: de sensorframecomponenten uit vgl. (7) van het artikel, of de kantelgecompenseerde horizontale en verticale intensiteiten, die niet veranderen met de koers van het apparaat (handapparaten).</translation>
    </message>
    <message>
        <source>Components</source>
        <translation>Componenten</translation>
    </message>
    <message>
        <source>Sequence length</source>
        <translation>Reekslengte</translation>
    </message>
    <message>
        <source>Readings per template, resampled by distance travelled (1 = a single reading, the paper). Longer sequences are more distinctive.</source>
        <translation>Meetwaarden per sjabloon, opnieuw bemonsterd naar afgelegde afstand (1 = één meetwaarde, het artikel). Langere reeksen zijn onderscheidender.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Pose cells and experience map&lt;/b&gt;</source>
        <translation>&lt;b&gt;Posecellen en ervaringskaart&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Cell size (m)</source>
        <translation>Celgrootte (m)</translation>
    </message>
    <message>
        <source>Metres per pose cell in x and y; one step should move the packet at most one cell.</source>
        <translation>Meters per posecel in x en y; één stap mag het pakket hoogstens één cel verplaatsen.</translation>
    </message>
    <message>
        <source>Pose cells θ</source>
        <translation>Posecellen θ</translation>
    </message>
    <message>
        <source>Number of heading cells (36 = 10° each, RatSLAM default).</source>
        <translation>Aantal koerscellen (36 = elk 10°, RatSLAM-standaard).</translation>
    </message>
    <message>
        <source>Experience threshold (cells)</source>
        <translation>Ervaringsdrempel (cellen)</translation>
    </message>
    <message>
        <source>A new experience when the pose-cell estimate moves further than this from the current experience (x, y and θ cells combined). RatSLAM default: 2.</source>
        <translation>Een nieuwe ervaring wanneer de posecelschatting verder dan dit van de huidige ervaring af beweegt (x-, y- en θ-cellen samen). RatSLAM-standaard: 2.</translation>
    </message>
    <message>
        <source>Map correction</source>
        <translation>Kaartcorrectie</translation>
    </message>
    <message>
        <source>Share of each link&apos;s error corrected per relaxation pass of the experience map. RatSLAM default: 0.5.</source>
        <translation>Deel van de fout van elke verbinding dat per relaxatieronde van de ervaringskaart wordt gecorrigeerd. RatSLAM-standaard: 0,5.</translation>
    </message>
    <message>
        <source>Relaxation passes</source>
        <translation>Relaxatierondes</translation>
    </message>
    <message>
        <source>Relaxation passes over all links after every change of the map. RatSLAM default: 10.</source>
        <translation>Relaxatierondes over alle verbindingen na elke wijziging van de kaart. RatSLAM-standaard: 10.</translation>
    </message>
</context>
<context>
    <name>lodestone::app::StatisticsPage</name>
    <message>
        <source>Field variation and coverage per site (paper, Tables VII–VIII)</source>
        <translation>Veldvariatie en dekking per locatie (artikel, tabellen VII–VIII)</translation>
    </message>
    <message>
        <source>σ is the standard deviation of a component over all fingerprints of the site: the larger it is, the more the field changes from cell to cell and the easier cells are to tell apart. The paper measured σ X′/Y′/Z′ of 5.70/4.63/5.11 µT in a house, 5.49/5.52/4.65 in an apartment and 6.99/4.84/8.08 in a lab (Table VII), against 1.45/1.28/0.55 in a garden and 3.53/3.30/2.65 in a street (Table VIII).</source>
        <translation>σ is de standaardafwijking van een component over alle vingerafdrukken van de locatie: hoe groter, hoe meer het veld van cel tot cel verandert en hoe makkelijker cellen te onderscheiden zijn. Het artikel mat σ X′/Y′/Z′ van 5,70/4,63/5,11 µT in een huis, 5,49/5,52/4,65 in een appartement en 6,99/4,84/8,08 in een lab (tabel VII), tegenover 1,45/1,28/0,55 in een tuin en 3,53/3,30/2,65 in een straat (tabel VIII).</translation>
    </message>
</context>
<context>
    <name>lodestone::app::SurveyPage</name>
    <message>
        <source>%v / %m samples, %1 s left</source>
        <translation>%v / %m samples, nog %1 s</translation>
    </message>
    <message>
        <source>%v / %m samples</source>
        <translation>%v / %m samples</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Use the simulated sensor</source>
        <translation>De gesimuleerde sensor gebruiken</translation>
    </message>
    <message>
        <source>A sensor without hardware in the demo building&apos;s field; it moves to each cell you capture.</source>
        <translation>Een sensor zonder hardware in het veld van het demogebouw; hij gaat naar elke cel die u vastlegt.</translation>
    </message>
    <message>
        <source>Survey progress</source>
        <translation>Voortgang opmeting</translation>
    </message>
    <message>
        <source>Re-capture</source>
        <translation>Opnieuw vastleggen</translation>
    </message>
    <message>
        <source>Keep</source>
        <translation>Behouden</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Ongedaan maken</translation>
    </message>
    <message>
        <source>Undone: %1</source>
        <translation>Ongedaan gemaakt: %1</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Opnieuw</translation>
    </message>
    <message>
        <source>Redone: %1</source>
        <translation>Opnieuw uitgevoerd: %1</translation>
    </message>
    <message>
        <source>A capture is running: wait for it or cancel it first.</source>
        <translation>Er loopt een vastlegging: wacht tot die klaar is of annuleer die eerst.</translation>
    </message>
    <message>
        <source>No sensor. Connect one on the Sensor page, or use the simulated sensor.</source>
        <translation>Geen sensor. Verbind er een op de pagina Sensor, of gebruik de gesimuleerde sensor.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>No captures yet</source>
        <translation>Nog niets vastgelegd</translation>
    </message>
    <message>
        <source>Not yet on disk: the first capture creates an autosave file.</source>
        <translation>Nog niet op schijf: de eerste vastlegging maakt een autosave-bestand aan.</translation>
    </message>
    <message>
        <source>Every cell is saved as it completes, to the autosave file %1. Use File → Save As to name it.</source>
        <translation>Elke cel wordt bij voltooiing opgeslagen in het autosave-bestand %1. Gebruik Bestand → Opslaan als om het een naam te geven.</translation>
    </message>
    <message>
        <source>Every cell is saved to %1 as it completes.</source>
        <translation>Elke cel wordt bij voltooiing opgeslagen in %1.</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>Vastleggen</translation>
    </message>
    <message>
        <source> samples</source>
        <translation> samples</translation>
    </message>
    <message>
        <source>Samples averaged per cell (the paper uses 200).</source>
        <translation>Samples gemiddeld per cel (het artikel gebruikt 200).</translation>
    </message>
    <message>
        <source>Per cell:</source>
        <translation>Per cel:</translation>
    </message>
    <message>
        <source> µT</source>
        <translation> µT</translation>
    </message>
    <message>
        <source>A capture whose standard deviation exceeds this on any component is flagged as unstable.</source>
        <translation>Een vastlegging waarvan de standaardafwijking dit op een component overschrijdt, wordt als instabiel gemarkeerd.</translation>
    </message>
    <message>
        <source>Stability limit (sd):</source>
        <translation>Stabiliteitsgrens (sd):</translation>
    </message>
    <message>
        <source>Hold the sensor still</source>
        <translation>Houd de sensor stil</translation>
    </message>
    <message>
        <source>Cancel capture</source>
        <translation>Vastleggen annuleren</translation>
    </message>
    <message>
        <source>Click an empty cell on the plan to capture it; click a captured one to select it.</source>
        <translation>Klik op een lege cel op de plattegrond om die vast te leggen; klik op een vastgelegde cel om die te selecteren.</translation>
    </message>
    <message>
        <source>Selected cell</source>
        <translation>Geselecteerde cel</translation>
    </message>
    <message>
        <source>Note for this cell (e.g. “next to the radiator”)</source>
        <translation>Notitie voor deze cel (bijv. “naast de radiator”)</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Verwijderen</translation>
    </message>
    <message>
        <source>No cell selected.</source>
        <translation>Geen cel geselecteerd.</translation>
    </message>
    <message>
        <source>Cell at (%1, %2) m</source>
        <translation>Cel op (%1, %2) m</translation>
    </message>
    <message>
        <source>
F %1 µT (sd %2)
X&apos; %3, Y&apos; %4, Z&apos; %5 µT
%6 samples, largest sd %7 µT%8
%9, %10</source>
        <translation>
F %1 µT (sd %2)
X&apos; %3, Y&apos; %4, Z&apos; %5 µT
%6 samples, grootste sd %7 µT%8
%9, %10</translation>
    </message>
    <message>
        <source> — unstable</source>
        <translation> — instabiel</translation>
    </message>
    <message>
        <source>
Capturing…</source>
        <translation>
Wordt vastgelegd…</translation>
    </message>
    <message>
        <source>
Not captured yet.</source>
        <translation>
Nog niet vastgelegd.</translation>
    </message>
    <message>
        <source>Walk mode</source>
        <translation>Meetloopmodus</translation>
    </message>
    <message>
        <source>Start walk</source>
        <translation>Meetloop starten</translation>
    </message>
    <message>
        <source>Finish</source>
        <translation>Voltooien</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuleren</translation>
    </message>
    <message>
        <source>Bin walks into cells</source>
        <translation>Meetlopen in cellen indelen</translation>
    </message>
    <message>
        <source>Average the walks&apos; samples per grid cell into fingerprints for the cells not captured yet.</source>
        <translation>De samples van de meetlopen per rastercel middelen tot vingerafdrukken voor de cellen die nog niet zijn vastgelegd.</translation>
    </message>
    <message>
        <source>Recording: %1 samples, %2 waypoints. Click the plan where you are as you pass landmarks.</source>
        <translation>Opname: %1 samples, %2 waypoints. Klik op de plattegrond waar u bent wanneer u herkenningspunten passeert.</translation>
    </message>
    <message numerus="yes">
        <source>%n walk(s) stored for this site.</source>
        <translation>
            <numerusform>%n meetloop opgeslagen voor deze locatie.</numerusform>
            <numerusform>%n meetlopen opgeslagen voor deze locatie.</numerusform>
        </translation>
    </message>
    <message>
        <source>Map confidence</source>
        <translation>Kaartbetrouwbaarheid</translation>
    </message>
    <message>
        <source>From the Gaussian-process map of F: the share of the walkable cells where the map&apos;s
predicted sd is at or below the target, and the cells that would help it most.</source>
        <translation>Uit de Gaussisch-proceskaart van F: het aandeel beloopbare cellen waar de voorspelde sd
van de kaart op of onder het doel ligt, en de cellen die de kaart het meest zouden helpen.</translation>
    </message>
    <message>
        <source>How well the map must know the field (predicted sd) for a cell to count as known</source>
        <translation>Hoe goed de kaart het veld moet kennen (voorspelde sd) om een cel als bekend te tellen</translation>
    </message>
    <message>
        <source>Show next cells</source>
        <translation>Volgende cellen tonen</translation>
    </message>
    <message>
        <source>Ring the cells where a capture would reduce the map&apos;s uncertainty most,
numbered best first and at least 1 m apart; follow them or not</source>
        <translation>Omcirkel de cellen waar een meting de onzekerheid van de kaart het meest verkleint,
genummerd van best naar minder goed en minstens 1 m uit elkaar; volg ze of niet</translation>
    </message>
    <message>
        <source>Target sd:</source>
        <translation>Doel-sd:</translation>
    </message>
    <message>
        <source>%1 (x %2, y %3 m)</source>
        <translation>%1 (x %2, y %3 m)</translation>
    </message>
    <message>
        <source>cell</source>
        <translation>cel</translation>
    </message>
    <message>
        <source>%1. %2, sd %3 %4</source>
        <translation>%1. %2, sd %3 %4</translation>
    </message>
    <message>
        <source>%1. %2</source>
        <translation>%1. %2</translation>
    </message>
    <message>
        <source>Next cells to measure:
%1</source>
        <translation>Volgende cellen om te meten:
%1</translation>
    </message>
</context>
<context>
    <name>lodestone::core</name>
    <message>
        <source>gaps %1 % &gt;= %2 %</source>
        <translation>gaten %1 % &gt;= %2 %</translation>
    </message>
    <message>
        <source>variance %1 % &gt;= %2 %</source>
        <translation>variantie %1 % &gt;= %2 %</translation>
    </message>
    <message>
        <source>wobble %1 % &gt;= %2 %</source>
        <translation>schommeling %1 % &gt;= %2 %</translation>
    </message>
    <message>
        <source>fit error %1 % &gt;= %2 %</source>
        <translation>fitfout %1 % &gt;= %2 %</translation>
    </message>
    <message>
        <source>field %1 uT outside the accepted geomagnetic range</source>
        <translation>veld %1 µT buiten het aanvaarde geomagnetische bereik</translation>
    </message>
    <message>
        <source>field %1 uT is %2 % from the expected %3 uT</source>
        <translation>veld %1 µT wijkt %2 % af van de verwachte %3 µT</translation>
    </message>
    <message>
        <source>requested: circle fit in the %1 plane (rotation about %2&apos;)</source>
        <translation>gevraagd: cirkelfit in het %1-vlak (rotatie om %2&apos;)</translation>
    </message>
    <message>
        <source>requested: %1 (%2-parameter fit)</source>
        <translation>gevraagd: %1 (fit met %2 parameters)</translation>
    </message>
    <message>
        <source>auto: the samples lie in a plane (thickness %1 &lt; %2): a planar rotation about %3&apos;, circle fit in the %4 plane; the %3&apos; offset is not observable</source>
        <translation>auto: de samples liggen in een vlak (dikte %1 &lt; %2): een vlakke rotatie om %3&apos;, cirkelfit in het %4-vlak; de %3&apos;-offset is niet waarneembaar</translation>
    </message>
    <message>
        <source>auto: sphere (hard iron only)</source>
        <translation>auto: bol (alleen hard iron)</translation>
    </message>
    <message>
        <source>auto: %1: fit error %2 % against %3 % for the %4 (%5 samples, gaps %6 %)</source>
        <translation>auto: %1: fitfout %2 % tegen %3 % voor de %4 (%5 samples, gaten %6 %)</translation>
    </message>
    <message>
        <source>auto: sphere (hard iron only); the ellipsoids did not improve the fit by the margin</source>
        <translation>auto: bol (alleen hard iron); de ellipsoïden verbeterden de fit niet voldoende</translation>
    </message>
    <message>
        <source>auto: sphere (hard iron only); %1</source>
        <translation>auto: bol (alleen hard iron); %1</translation>
    </message>
    <message>
        <source>the database has no rooms</source>
        <translation>de database heeft geen ruimtes</translation>
    </message>
</context>
<context>
    <name>lodestone::models</name>
    <message>
        <source>the device is held at the survey&apos;s orientation</source>
        <translation>het apparaat wordt in de oriëntatie van de opmeting gehouden</translation>
    </message>
    <message>
        <source>Orientation fixed: %1, so the sensor axes point as they did during the survey.</source>
        <translation>Oriëntatie vast: %1, zodat de sensorassen wijzen zoals tijdens de opmeting.</translation>
    </message>
    <message>
        <source>Waiting for the first sample to show whether the sensor reports gravity.</source>
        <translation>Wachten op de eerste sample om te zien of de sensor de zwaartekracht meldt.</translation>
    </message>
    <message>
        <source>The sensor reports gravity, so the tilt-compensated horizontal and vertical components do not depend on how it is held.</source>
        <translation>De sensor meldt de zwaartekracht, dus de kantelgecompenseerde horizontale en verticale componenten hangen niet af van hoe hij wordt gehouden.</translation>
    </message>
    <message>
        <source>The sensor reports gravity, but the database was surveyed without it (it has no tilt-compensated H, Z), so only the total intensity is comparable.</source>
        <translation>De sensor meldt de zwaartekracht, maar de database is zonder zwaartekracht opgemeten (hij heeft geen kantelgecompenseerde H, Z), dus alleen de totale intensiteit is vergelijkbaar.</translation>
    </message>
    <message>
        <source>The sensor reports no gravity, and only the total intensity does not depend on the device&apos;s orientation.</source>
        <translation>De sensor meldt geen zwaartekracht, en alleen de totale intensiteit hangt niet af van de oriëntatie van het apparaat.</translation>
    </message>
    <message>
        <source>total intensity |B|, independent of how the device is held</source>
        <translation>totale intensiteit |B|, onafhankelijk van hoe het apparaat wordt gehouden</translation>
    </message>
    <message>
        <source>sensor x axis (depends on heading)</source>
        <translation>x-as van de sensor (hangt af van de koers)</translation>
    </message>
    <message>
        <source>sensor y axis (depends on heading)</source>
        <translation>y-as van de sensor (hangt af van de koers)</translation>
    </message>
    <message>
        <source>sensor z axis (vertical when the device is held level)</source>
        <translation>z-as van de sensor (verticaal als het apparaat waterpas wordt gehouden)</translation>
    </message>
    <message>
        <source>sensor-frame horizontal sqrt(X&apos;² + Y&apos;²), heading-invariant when level</source>
        <translation>horizontaal in het sensorframe sqrt(X&apos;² + Y&apos;²), koersonafhankelijk als waterpas</translation>
    </message>
    <message>
        <source>tilt-compensated vertical component (needs gravity)</source>
        <translation>kantelgecompenseerde verticale component (vereist zwaartekracht)</translation>
    </message>
    <message>
        <source>tilt-compensated horizontal component (needs gravity)</source>
        <translation>kantelgecompenseerde horizontale component (vereist zwaartekracht)</translation>
    </message>
    <message>
        <source>The walk &apos;%1&apos; has fewer than two samples.</source>
        <translation>De meetloop &apos;%1&apos; heeft minder dan twee samples.</translation>
    </message>
    <message>
        <source>Odometry from ground truth needs a position for every sample; &apos;%1&apos; has none or a gap.</source>
        <translation>Odometrie uit de grondwaarheid vereist een positie voor elke sample; &apos;%1&apos; heeft er geen of heeft een gat.</translation>
    </message>
    <message>
        <source>Wheel odometry reads the v and w columns of a walk CSV; open the walk from its CSV file.</source>
        <translation>Wielodometrie leest de v- en w-kolommen van een meetloop-CSV; open de meetloop vanuit zijn CSV-bestand.</translation>
    </message>
    <message>
        <source>No odometry for &apos;%1&apos;: %2</source>
        <translation>Geen odometrie voor &apos;%1&apos;: %2</translation>
    </message>
    <message>
        <source>Cannot read the walk %1: %2</source>
        <translation>Kan de meetloop %1 niet lezen: %2</translation>
    </message>
</context>
<context>
    <name>lodestone::models::CalibrationStore</name>
    <message>
        <source>The calibration could not be stored in the project.</source>
        <translation>De kalibratie kon niet in het project worden opgeslagen.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::CalibrationUploader</name>
    <message>
        <source>This sensor does not report its calibration back (it is no MotionCal-firmware device), so a calibration sent to it could not be confirmed.</source>
        <translation>Deze sensor meldt zijn kalibratie niet terug (het is geen apparaat met MotionCal-firmware), dus een verzonden kalibratie kon niet worden bevestigd.</translation>
    </message>
    <message>
        <source>The calibration cannot be sent: %1</source>
        <translation>De kalibratie kan niet worden verzonden: %1</translation>
    </message>
    <message>
        <source>The calibration could not be written to %1 (is it connected?).</source>
        <translation>De kalibratie kon niet naar %1 worden geschreven (is het verbonden?).</translation>
    </message>
    <message>
        <source>Sent %1 bytes; waiting for the device to echo its new calibration…</source>
        <translation>%1 bytes verzonden; wachten tot het apparaat zijn nieuwe kalibratie terugstuurt…</translation>
    </message>
    <message>
        <source>Sending cancelled.</source>
        <translation>Verzenden geannuleerd.</translation>
    </message>
    <message>
        <source>The device confirmed the calibration (its Cal1 and Cal2 echo match what was sent).</source>
        <translation>Het apparaat heeft de kalibratie bevestigd (de teruggestuurde Cal1 en Cal2 komen overeen met wat is verzonden).</translation>
    </message>
    <message>
        <source>offsets (Cal1)</source>
        <translation>offsets (Cal1)</translation>
    </message>
    <message>
        <source> and </source>
        <translation> en </translation>
    </message>
    <message>
        <source>soft-iron matrix (Cal2)</source>
        <translation>soft-iron-matrix (Cal2)</translation>
    </message>
    <message>
        <source>The device echoed a different calibration: its %1 do not match what was sent. The device may not have stored it; send again.</source>
        <translation>Het apparaat stuurde een andere kalibratie terug: de %1 komen niet overeen met wat is verzonden. Het apparaat heeft haar mogelijk niet opgeslagen; verzend opnieuw.</translation>
    </message>
    <message>
        <source>No calibration echo from the device within %1 s; it may not have stored the calibration.</source>
        <translation>Geen teruggestuurde kalibratie van het apparaat binnen %1 s; het heeft de kalibratie mogelijk niet opgeslagen.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::CalibrationWizard</name>
    <message>
        <source>The sensor changed, so the calibration was restarted.</source>
        <translation>De sensor is gewijzigd, dus de kalibratie is opnieuw gestart.</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Live check</source>
        <translation>Livecontrole</translation>
    </message>
    <message>
        <source>Rotate</source>
        <translation>Draaien</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Controleren</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Opslaan</translation>
    </message>
    <message>
        <source>Waiting for samples from the sensor…</source>
        <translation>Wachten op samples van de sensor…</translation>
    </message>
    <message>
        <source>Uncalibrated |B| = %1 µT, within the Earth&apos;s field range (%2–%3 µT).</source>
        <translation>Ongekalibreerde |B| = %1 µT, binnen het bereik van het aardmagnetisch veld (%2–%3 µT).</translation>
    </message>
    <message>
        <source>Uncalibrated |B| = %1 µT is outside the Earth&apos;s field range (%2–%3 µT): check the sensor&apos;s unit and scale, and keep it away from magnets, steel and electronics.</source>
        <translation>Ongekalibreerde |B| = %1 µT ligt buiten het bereik van het aardmagnetisch veld (%2–%3 µT): controleer de eenheid en schaal van de sensor, en houd hem uit de buurt van magneten, staal en elektronica.</translation>
    </message>
    <message>
        <source>Connect a sensor on the Sensor page first.</source>
        <translation>Verbind eerst een sensor op de pagina Sensor.</translation>
    </message>
    <message>
        <source>No calibration can be made from these samples yet: %1</source>
        <translation>Uit deze samples kan nog geen kalibratie worden gemaakt: %1</translation>
    </message>
    <message>
        <source>the metrics have not yet been good together</source>
        <translation>de maten zijn nog niet tegelijk goed geweest</translation>
    </message>
    <message>
        <source>This calibration is not acceptable yet: %1.</source>
        <translation>Deze kalibratie is nog niet acceptabel: %1.</translation>
    </message>
    <message>
        <source>; </source>
        <translation>; </translation>
    </message>
    <message>
        <source>There is no calibration to save.</source>
        <translation>Er is geen kalibratie om op te slaan.</translation>
    </message>
    <message>
        <source>Only an acceptable calibration can be sent to the device.</source>
        <translation>Alleen een acceptabele kalibratie kan naar het apparaat worden verzonden.</translation>
    </message>
    <message>
        <source>Press Start to read the sensor&apos;s field.</source>
        <translation>Druk op Starten om het veld van de sensor te lezen.</translation>
    </message>
    <message>
        <source>Connect a sensor on the Sensor page, then press Start.</source>
        <translation>Verbind een sensor op de pagina Sensor en druk dan op Starten.</translation>
    </message>
    <message>
        <source>Hold the sensor still while its field is read.</source>
        <translation>Houd de sensor stil terwijl zijn veld wordt gelezen.</translation>
    </message>
    <message>
        <source>The field reads well. Press Rotate and turn the sensor slowly through every orientation.</source>
        <translation>Het veld wordt goed gelezen. Druk op Draaien en draai de sensor langzaam door alle oriëntaties.</translation>
    </message>
    <message>
        <source>Enough samples: press Review.</source>
        <translation>Genoeg samples: druk op Controleren.</translation>
    </message>
    <message>
        <source>Coverage and fit are good: press Review.</source>
        <translation>Dekking en fit zijn goed: druk op Controleren.</translation>
    </message>
    <message>
        <source>Too fast: hold still a moment, then turn the sensor slowly and smoothly.</source>
        <translation>Te snel: houd hem even stil en draai de sensor dan langzaam en gelijkmatig.</translation>
    </message>
    <message>
        <source>Rotate the sensor: tumble it slowly through every orientation (or one full turn flat on a table).</source>
        <translation>Draai de sensor: kantel hem langzaam door alle oriëntaties (of één volle slag plat op een tafel).</translation>
    </message>
    <message>
        <source>Keep rotating: %1 of %2 regions still empty.</source>
        <translation>Blijf draaien: %1 van %2 gebieden nog leeg.</translation>
    </message>
    <message>
        <source>Keep rotating: %1 samples so far.</source>
        <translation>Blijf draaien: tot nu toe %1 samples.</translation>
    </message>
    <message>
        <source>Check the circles, then Save.</source>
        <translation>Controleer de cirkels en kies dan Opslaan.</translation>
    </message>
    <message>
        <source>Not acceptable yet: go back and rotate more.</source>
        <translation>Nog niet acceptabel: ga terug en draai meer.</translation>
    </message>
    <message>
        <source>Saved. Later samples of this sensor are corrected.</source>
        <translation>Opgeslagen. Latere samples van deze sensor worden gecorrigeerd.</translation>
    </message>
    <message>
        <source>Gaps</source>
        <translation>Gaten</translation>
    </message>
    <message>
        <source>Variance</source>
        <translation>Variantie</translation>
    </message>
    <message>
        <source>Wobble</source>
        <translation>Slingering</translation>
    </message>
    <message>
        <source>Fit error</source>
        <translation>Fitfout</translation>
    </message>
</context>
<context>
    <name>lodestone::models::CaptureSession</name>
    <message>
        <source>The sensor stopped sending samples.</source>
        <translation>De sensor stuurt geen samples meer.</translation>
    </message>
    <message>
        <source>The sensor was replaced.</source>
        <translation>De sensor is vervangen.</translation>
    </message>
    <message>
        <source>A capture is already running.</source>
        <translation>Er loopt al een vastlegging.</translation>
    </message>
    <message>
        <source>No sensor is streaming: connect one on the Sensor page.</source>
        <translation>Er streamt geen sensor: verbind er een op de pagina Sensor.</translation>
    </message>
    <message>
        <source>A capture needs at least one sample.</source>
        <translation>Een vastlegging vereist minstens één sample.</translation>
    </message>
    <message>
        <source>The sensor reported an error.</source>
        <translation>De sensor meldde een fout.</translation>
    </message>
    <message>
        <source>The sensor disconnected.</source>
        <translation>De verbinding met de sensor is verbroken.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::DiagnosticsInterferenceModel</name>
    <message>
        <source>The sensor was changed; the interference test stopped.</source>
        <translation>De sensor is gewijzigd; de storingstest is gestopt.</translation>
    </message>
    <message>
        <source>ongoing</source>
        <translation>lopend</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Start (s)</source>
        <translation>Begin (s)</translation>
    </message>
    <message>
        <source>End (s)</source>
        <translation>Einde (s)</translation>
    </message>
    <message>
        <source>Duration (s)</source>
        <translation>Duur (s)</translation>
    </message>
    <message>
        <source>Peak deviation (%1)</source>
        <translation>Piekafwijking (%1)</translation>
    </message>
    <message>
        <source>ΔF at peak (%1)</source>
        <translation>ΔF bij piek (%1)</translation>
    </message>
    <message>
        <source>Invalid interference test settings: %1.</source>
        <translation>Ongeldige instellingen voor de storingstest: %1.</translation>
    </message>
    <message>
        <source>Connect a sensor first: the interference test reads the streaming sensor.</source>
        <translation>Verbind eerst een sensor: de storingstest leest de streamende sensor.</translation>
    </message>
    <message>
        <source>There is no interference test to save yet.</source>
        <translation>Er is nog geen storingstest om op te slaan.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::DiagnosticsStaticTestModel</name>
    <message>
        <source>The sensor was changed during the static test; the test was stopped after %1 samples.</source>
        <translation>De sensor is tijdens de statische test gewijzigd; de test is na %1 samples gestopt.</translation>
    </message>
    <message>
        <source>The sensor failed during the static test; the test was stopped after %1 samples.</source>
        <translation>De sensor is tijdens de statische test uitgevallen; de test is na %1 samples gestopt.</translation>
    </message>
    <message>
        <source>%1 standard errors: above about 3 the shift is more than sensor noise.</source>
        <translation>%1 standaardfouten: boven ongeveer 3 is de verschuiving meer dan sensorruis.</translation>
    </message>
    <message>
        <source>As the paper&apos;s Table V: reference ÷ this run × 100 %; 100 % means equal.</source>
        <translation>Zoals tabel V van het artikel: referentie ÷ deze run × 100 %; 100 % betekent gelijk.</translation>
    </message>
    <message>
        <source>Component</source>
        <translation>Component</translation>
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
        <translation>Verschuiving (%1)</translation>
    </message>
    <message>
        <source>A static test needs at least 2 samples.</source>
        <translation>Een statische test vereist minstens 2 samples.</translation>
    </message>
    <message>
        <source>Connect a sensor first: the static test reads the streaming sensor.</source>
        <translation>Verbind eerst een sensor: de statische test leest de streamende sensor.</translation>
    </message>
    <message>
        <source>Static test cancelled after %1 samples.</source>
        <translation>Statische test geannuleerd na %1 samples.</translation>
    </message>
    <message>
        <source>previous run</source>
        <translation>vorige run</translation>
    </message>
    <message>
        <source>There is no static test result to save yet.</source>
        <translation>Er is nog geen resultaat van een statische test om op te slaan.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::EvaluationModel</name>
    <message>
        <source>With the room known every estimate is restricted to the true room.</source>
        <translation>Met de ruimte bekend wordt elke schatting beperkt tot de werkelijke ruimte.</translation>
    </message>
    <message numerus="yes">
        <source>%n test position(s)</source>
        <translation>
            <numerusform>%n testpositie</numerusform>
            <numerusform>%n testposities</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n component(s) in the measurement model</source>
        <translation>
            <numerusform>%n component in het meetmodel</numerusform>
            <numerusform>%n componenten in het meetmodel</numerusform>
        </translation>
    </message>
    <message>
        <source>Mean [m]</source>
        <translation>Gemiddelde [m]</translation>
    </message>
    <message>
        <source>Median [m]</source>
        <translation>Mediaan [m]</translation>
    </message>
    <message>
        <source>90th percentile [m]</source>
        <translation>90e percentiel [m]</translation>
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
        <translation>Binnen 1 m [%]</translation>
    </message>
    <message>
        <source>Room correct [%]</source>
        <translation>Ruimte juist [%]</translation>
    </message>
    <message>
        <source>No site is open.</source>
        <translation>Er is geen locatie geopend.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>N/A</source>
        <translation>n.v.t.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::FieldStatisticsModel</name>
    <message>
        <source>sample standard deviation over the fingerprints (Tables VII-VIII)</source>
        <translation>steekproefstandaardafwijking over de vingerafdrukken (tabellen VII-VIII)</translation>
    </message>
    <message>
        <source>fingerprints with a value of this component</source>
        <translation>vingerafdrukken met een waarde voor deze component</translation>
    </message>
    <message>
        <source>Std [%1]</source>
        <translation>Sd [%1]</translation>
    </message>
    <message>
        <source>Mean [%1]</source>
        <translation>Gemiddelde [%1]</translation>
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
            <numerusform>%n sample van %1</numerusform>
            <numerusform>%n samples van %1</numerusform>
        </translation>
    </message>
    <message>
        <source>standard deviation of F over the samples of the cell</source>
        <translation>standaardafwijking van F over de samples van de cel</translation>
    </message>
    <message>
        <source>number of samples averaged</source>
        <translation>aantal gemiddelde samples</translation>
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
        <translation>Ruimte</translation>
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
        <translation>Er is geen locatie geopend.</translation>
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
        <translation>Er is geen locatie geopend.</translation>
    </message>
    <message>
        <source>No fingerprint of this site has %1.</source>
        <translation>Geen enkele vingerafdruk van deze locatie heeft %1.</translation>
    </message>
    <message>
        <source>No grid cell was measured in both surveys.</source>
        <translation>Geen enkele rastercel is in beide opmetingen gemeten.</translation>
    </message>
    <message>
        <source>sd of %1 [%2]</source>
        <translation>sd van %1 [%2]</translation>
    </message>
    <message>
        <source>No Gaussian-process map: %1</source>
        <translation>Geen Gaussisch-proceskaart: %1</translation>
    </message>
</context>
<context>
    <name>lodestone::models::IoError</name>
    <message>
        <source>The file was not found.</source>
        <translation>Het bestand is niet gevonden.</translation>
    </message>
    <message>
        <source>This is not a Lodestone file.</source>
        <translation>Dit is geen Lodestone-bestand.</translation>
    </message>
    <message>
        <source>The file was written by a newer Lodestone; update Lodestone to open it.</source>
        <translation>Het bestand is geschreven door een nieuwere Lodestone; werk Lodestone bij om het te openen.</translation>
    </message>
    <message>
        <source>The file is damaged; it was left as it is.</source>
        <translation>Het bestand is beschadigd; het is ongewijzigd gelaten.</translation>
    </message>
    <message>
        <source>The file&apos;s content is not in the expected format.</source>
        <translation>De inhoud van het bestand heeft niet de verwachte indeling.</translation>
    </message>
    <message>
        <source>The file could not be written.</source>
        <translation>Het bestand kon niet worden geschreven.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::LiveLocalizationModel</name>
    <message>
        <source>Off the map: for %1 s or longer, even the best-matching fingerprint differs from the reading by more than %2 σ in at least one of the compared components. A correct map explains a reading within 4 σ with probability 99.99 %; beyond it the device is outside the surveyed area, the sensor is not calibrated, or the room changed.</source>
        <translation>Buiten de kaart: gedurende %1 s of langer wijkt zelfs de best overeenkomende vingerafdruk meer dan %2 σ af van de meetwaarde in minstens één van de vergeleken componenten. Een juiste kaart verklaart een meetwaarde binnen 4 σ met een waarschijnlijkheid van 99,99 %; daarbuiten bevindt het apparaat zich buiten het opgemeten gebied, is de sensor niet gekalibreerd of is de ruimte veranderd.</translation>
    </message>
    <message>
        <source>Chosen by hand; automatic would compare %1. %2</source>
        <translation>Handmatig gekozen; automatisch zou %1 vergelijken. %2</translation>
    </message>
    <message>
        <source>The site has no fingerprints to localize against.</source>
        <translation>De locatie heeft geen vingerafdrukken om tegen te lokaliseren.</translation>
    </message>
    <message>
        <source>Sample not localized: %1.</source>
        <translation>Sample niet gelokaliseerd: %1.</translation>
    </message>
    <message>
        <source>Outside the map&apos;s band: for %1 s or longer, the reading&apos;s F differs from the Gaussian-process map at the best match by more than %2 times the sd the map expects of a reading there. The map predicts a reading within 3 sd with probability 99.7 %; beyond it the field has changed since the survey (moved furniture, new steel) or the sensor has an offset.</source>
        <translation>Buiten de band van de kaart: gedurende %1 s of langer wijkt F van de meting bij de beste overeenkomst meer dan %2 keer de sd die de kaart daar van een meting verwacht af van de Gaussisch-proceskaart. De kaart voorspelt een meting binnen 3 sd met kans 99,7 %; daarbuiten is het veld sinds de opname veranderd (verplaatst meubilair, nieuw staal) of heeft de sensor een offset.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::PlanEditor</name>
    <message>
        <source>Floor plans (*.png *.jpg *.jpeg *.pdf);;All files (*)</source>
        <translation>Plattegronden (*.png *.jpg *.jpeg *.pdf);;Alle bestanden (*)</translation>
    </message>
    <message>
        <source>Floor plans (*.png *.jpg *.jpeg);;All files (*)</source>
        <translation>Plattegronden (*.png *.jpg *.jpeg);;Alle bestanden (*)</translation>
    </message>
    <message>
        <source>No site is open.</source>
        <translation>Er is geen locatie geopend.</translation>
    </message>
    <message>
        <source>The change could not be recorded.</source>
        <translation>De wijziging kon niet worden vastgelegd.</translation>
    </message>
    <message>
        <source>%1: not a readable PDF file.</source>
        <translation>%1: geen leesbaar PDF-bestand.</translation>
    </message>
    <message numerus="yes">
        <source>%1 has %n page(s); page %2 does not exist.</source>
        <translation>
            <numerusform>%1 heeft %n pagina; pagina %2 bestaat niet.</numerusform>
            <numerusform>%1 heeft %n pagina&apos;s; pagina %2 bestaat niet.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: page %2 could not be rendered.</source>
        <translation>%1: pagina %2 kon niet worden weergegeven.</translation>
    </message>
    <message>
        <source>This build of Lodestone cannot read PDF files (it was built without Qt PDF, Debian package qt6-pdf-dev). Export the page as PNG and import that.</source>
        <translation>Deze build van Lodestone kan geen PDF-bestanden lezen (hij is gebouwd zonder Qt PDF, Debian-pakket qt6-pdf-dev). Exporteer de pagina als PNG en importeer die.</translation>
    </message>
    <message>
        <source>%1: cannot be read (%2).</source>
        <translation>%1: kan niet worden gelezen (%2).</translation>
    </message>
    <message>
        <source>%1: not a PNG or JPEG image Lodestone can read.</source>
        <translation>%1: geen PNG- of JPEG-afbeelding die Lodestone kan lezen.</translation>
    </message>
    <message>
        <source>Import floor plan %1</source>
        <translation>Plattegrond %1 importeren</translation>
    </message>
    <message>
        <source>Set plan scale to %1 m/px</source>
        <translation>Plattegrondschaal op %1 m/px zetten</translation>
    </message>
    <message>
        <source>The new scale could not be recorded.</source>
        <translation>De nieuwe schaal kon niet worden vastgelegd.</translation>
    </message>
    <message>
        <source>The origin must be a point on the plan.</source>
        <translation>De oorsprong moet een punt op de plattegrond zijn.</translation>
    </message>
    <message>
        <source>Move the site origin</source>
        <translation>De oorsprong van de locatie verplaatsen</translation>
    </message>
    <message>
        <source>The new origin could not be recorded.</source>
        <translation>De nieuwe oorsprong kon niet worden vastgelegd.</translation>
    </message>
    <message>
        <source>The grid cell must be between 0.1 m and 10 m.</source>
        <translation>De rastercel moet tussen 0,1 m en 10 m liggen.</translation>
    </message>
    <message>
        <source>Set grid to %1 m</source>
        <translation>Raster op %1 m zetten</translation>
    </message>
    <message>
        <source>Room %1</source>
        <translation>Ruimte %1</translation>
    </message>
    <message>
        <source>There is already a room called %1.</source>
        <translation>Er is al een ruimte met de naam %1.</translation>
    </message>
    <message>
        <source>A room needs at least three corners around a real area.</source>
        <translation>Een ruimte vereist minstens drie hoeken rond een echte oppervlakte.</translation>
    </message>
    <message>
        <source>Add room %1</source>
        <translation>Ruimte %1 toevoegen</translation>
    </message>
    <message>
        <source>An obstacle needs an area (drag two opposite corners).</source>
        <translation>Een obstakel vereist een oppervlakte (sleep twee tegenoverliggende hoeken).</translation>
    </message>
    <message>
        <source>Mark obstacle</source>
        <translation>Obstakel markeren</translation>
    </message>
    <message>
        <source>Remove room %1</source>
        <translation>Ruimte %1 verwijderen</translation>
    </message>
    <message>
        <source>Remove obstacle</source>
        <translation>Obstakel verwijderen</translation>
    </message>
    <message>
        <source>Click a point away from the origin, in the direction the site&apos;s x axis should run.</source>
        <translation>Klik op een punt weg van de oorsprong, in de richting waarin de x-as van de locatie moet lopen.</translation>
    </message>
    <message>
        <source>Turn the site x axis to %1°</source>
        <translation>De x-as van de locatie naar %1° draaien</translation>
    </message>
    <message>
        <source>The new axis direction could not be recorded.</source>
        <translation>De nieuwe asrichting kon niet worden vastgelegd.</translation>
    </message>
    <message>
        <source>The latitude must be between -89° and 89°.</source>
        <translation>De breedtegraad moet tussen -89° en 89° liggen.</translation>
    </message>
    <message>
        <source>The longitude must be between -180° and 180°.</source>
        <translation>De lengtegraad moet tussen -180° en 180° liggen.</translation>
    </message>
    <message>
        <source>The bearing must be a number of degrees.</source>
        <translation>De richting moet een aantal graden zijn.</translation>
    </message>
    <message>
        <source>Set geo-reference</source>
        <translation>Georeferentie instellen</translation>
    </message>
    <message>
        <source>Remove geo-reference</source>
        <translation>Georeferentie verwijderen</translation>
    </message>
</context>
<context>
    <name>lodestone::models::ProjectModel</name>
    <message>
        <source>%1: could not be read (%2).</source>
        <translation>%1: kon niet worden gelezen (%2).</translation>
    </message>
    <message>
        <source>%1: could not be written (%2).</source>
        <translation>%1: kon niet worden geschreven (%2).</translation>
    </message>
    <message>
        <source>Cannot create the autosave folder %1: nothing was recorded.</source>
        <translation>Kan de autosave-map %1 niet aanmaken: er is niets vastgelegd.</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Naamloos</translation>
    </message>
    <message>
        <source>Cannot write the project file (%1): nothing was recorded.</source>
        <translation>Kan het projectbestand niet schrijven (%1): er is niets vastgelegd.</translation>
    </message>
    <message>
        <source>The change was not recorded: %1</source>
        <translation>De wijziging is niet vastgelegd: %1</translation>
    </message>
    <message>
        <source>The fingerprint to delete is no longer in the project.</source>
        <translation>De te verwijderen vingerafdruk staat niet meer in het project.</translation>
    </message>
    <message>
        <source>The fingerprint to change is no longer in the project.</source>
        <translation>De te wijzigen vingerafdruk staat niet meer in het project.</translation>
    </message>
    <message>
        <source>The walk to delete is no longer in the project.</source>
        <translation>De te verwijderen meetloop staat niet meer in het project.</translation>
    </message>
    <message>
        <source>The calibration was not recorded: %1</source>
        <translation>De kalibratie is niet vastgelegd: %1</translation>
    </message>
    <message>
        <source>The new plan frame was not recorded (the old one is kept): %1</source>
        <translation>Het nieuwe plattegrondkader is niet vastgelegd (het oude blijft behouden): %1</translation>
    </message>
    <message>
        <source>A floor needs a name.</source>
        <translation>Een verdieping heeft een naam nodig.</translation>
    </message>
    <message>
        <source>There is already a floor called “%1”; choose another name.</source>
        <translation>Er is al een verdieping met de naam “%1”; kies een andere naam.</translation>
    </message>
    <message>
        <source>The floor was not added: %1</source>
        <translation>De verdieping is niet toegevoegd: %1</translation>
    </message>
    <message>
        <source>The floor was not removed: %1</source>
        <translation>De verdieping is niet verwijderd: %1</translation>
    </message>
    <message>
        <source>Add floor %1</source>
        <translation>Verdieping %1 toevoegen</translation>
    </message>
    <message>
        <source>The floor could not be recorded in the project file.</source>
        <translation>De verdieping kon niet in het projectbestand worden vastgelegd.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::ReportModel</name>
    <message>
        <source>No report: %1.</source>
        <translation>Geen rapport: %1.</translation>
    </message>
    <message>
        <source>%1, route %2 (Table XI)</source>
        <translation>%1, route %2 (tabel XI)</translation>
    </message>
    <message>
        <source>%1, room known (Table X)</source>
        <translation>%1, ruimte bekend (tabel X)</translation>
    </message>
    <message>
        <source>%1, room unknown (Table IX)</source>
        <translation>%1, ruimte onbekend (tabel IX)</translation>
    </message>
    <message>
        <source>%1, room known</source>
        <translation>%1, ruimte bekend</translation>
    </message>
    <message>
        <source>Build the report first.</source>
        <translation>Stel eerst het rapport samen.</translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation>Kan %1 niet schrijven.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::RouteModel</name>
    <message>
        <source>The site has no fingerprints to estimate a route against.</source>
        <translation>De locatie heeft geen vingerafdrukken om een route tegen te schatten.</translation>
    </message>
    <message>
        <source>The site has no recorded walk. Record or import a route with ground truth first.</source>
        <translation>De locatie heeft geen opgenomen meetloop. Neem eerst een route met grondwaarheid op of importeer er een.</translation>
    </message>
    <message>
        <source>No route point could be estimated: %1</source>
        <translation>Er kon geen enkel routepunt worden geschat: %1</translation>
    </message>
    <message>
        <source>N/A</source>
        <translation>n.v.t.</translation>
    </message>
    <message>
        <source>room known
%1</source>
        <translation>ruimte bekend
%1</translation>
    </message>
    <message>
        <source>global
%1</source>
        <translation>globaal
%1</translation>
    </message>
    <message>
        <source>mean [m]</source>
        <translation>gemiddelde [m]</translation>
    </message>
    <message>
        <source>median [m]</source>
        <translation>mediaan [m]</translation>
    </message>
    <message>
        <source>90th percentile [m]</source>
        <translation>90e percentiel [m]</translation>
    </message>
    <message>
        <source>min [m]</source>
        <translation>min. [m]</translation>
    </message>
    <message>
        <source>max [m]</source>
        <translation>max. [m]</translation>
    </message>
    <message>
        <source>&lt; 1 m [%]</source>
        <translation>&lt; 1 m [%]</translation>
    </message>
    <message>
        <source>room [%]</source>
        <translation>ruimte [%]</translation>
    </message>
    <message>
        <source>route points</source>
        <translation>routepunten</translation>
    </message>
</context>
<context>
    <name>lodestone::models::SensorStatisticsModel</name>
    <message>
        <source>Quantity</source>
        <translation>Grootheid</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Waarde</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Toestand</translation>
    </message>
    <message>
        <source>No sensor</source>
        <translation>Geen sensor</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Bron</translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation>Protocol</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Samples</translation>
    </message>
    <message>
        <source>Rate (Hz)</source>
        <translation>Frequentie (Hz)</translation>
    </message>
    <message>
        <source>Last sample (s ago)</source>
        <translation>Laatste sample (s geleden)</translation>
    </message>
    <message>
        <source>Gaps</source>
        <translation>Onderbrekingen</translation>
    </message>
    <message>
        <source>Dropped (estimated)</source>
        <translation>Verloren (geschat)</translation>
    </message>
    <message>
        <source>Bytes received</source>
        <translation>Ontvangen bytes</translation>
    </message>
    <message>
        <source>Reconnects</source>
        <translation>Herverbindingen</translation>
    </message>
    <message>
        <source>Parse errors</source>
        <translation>Parseerfouten</translation>
    </message>
    <message>
        <source>  %1</source>
        <translation>  %1</translation>
    </message>
    <message>
        <source>Start-up lines skipped</source>
        <translation>Overgeslagen opstartregels</translation>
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
        <translation>Standaardafwijking van %1 over de vingerafdrukken van de locatie (artikel, tabellen VII–VIII)</translation>
    </message>
    <message>
        <source>Grid cells holding at least one fingerprint</source>
        <translation>Rastercellen met minstens één vingerafdruk</translation>
    </message>
    <message>
        <source>Surveyed cells times the cell area</source>
        <translation>Opgemeten cellen maal de celoppervlakte</translation>
    </message>
    <message>
        <source>Sum of the room outlines drawn on the plan</source>
        <translation>Som van de op de plattegrond getekende ruimte-omtrekken</translation>
    </message>
    <message>
        <source>Fingerprints</source>
        <translation>Vingerafdrukken</translation>
    </message>
    <message>
        <source>Surveyed cells</source>
        <translation>Opgemeten cellen</translation>
    </message>
    <message>
        <source>Cell size [m]</source>
        <translation>Celgrootte [m]</translation>
    </message>
    <message>
        <source>Surveyed area [m²]</source>
        <translation>Opgemeten oppervlakte [m²]</translation>
    </message>
    <message>
        <source>Room area [m²]</source>
        <translation>Ruimteoppervlakte [m²]</translation>
    </message>
</context>
<context>
    <name>lodestone::models::SlamModel</name>
    <message>
        <source>The connected source (%1) delivers magnetometer and IMU samples without odometry.</source>
        <translation>De verbonden bron (%1) levert magnetometer- en IMU-samples zonder odometrie.</translation>
    </message>
    <message>
        <source>No live source is connected.</source>
        <translation>Er is geen livebron verbonden.</translation>
    </message>
    <message>
        <source>RatSLAM needs odometry with every reading, and pedestrian dead reckoning needs the whole walk (to pick the heading axis), so live SLAM is not available yet: record the walk, then replay it here with PDR or wheel odometry.</source>
        <translation>RatSLAM heeft bij elke meetwaarde odometrie nodig, en gegist bestek voor voetgangers heeft de hele meetloop nodig (om de koersas te kiezen), dus live SLAM is nog niet beschikbaar: neem de meetloop op en speel hem hier af met PDR of wielodometrie.</translation>
    </message>
    <message>
        <source>The input has odometry or readings for only part of its %1 steps.</source>
        <translation>De invoer heeft odometrie of meetwaarden voor slechts een deel van zijn %1 stappen.</translation>
    </message>
    <message>
        <source>RatSLAM stopped at step %1: %2</source>
        <translation>RatSLAM gestopt bij stap %1: %2</translation>
    </message>
    <message>
        <source>Nothing to export: the run has not started.</source>
        <translation>Niets te exporteren: de run is niet gestart.</translation>
    </message>
    <message>
        <source>Export to %1 failed: %2</source>
        <translation>Exporteren naar %1 mislukt: %2</translation>
    </message>
</context>
<context>
    <name>lodestone::models::SourceManager</name>
    <message>
        <source>The stored calibration of %1 cannot be used: %2</source>
        <translation>De opgeslagen kalibratie van %1 kan niet worden gebruikt: %2</translation>
    </message>
</context>
<context>
    <name>lodestone::models::SurveyGuidanceModel</name>
    <message>
        <source>No walkable cells: draw the rooms on the floor plan first.</source>
        <translation>Geen beloopbare cellen: teken eerst de ruimtes op de plattegrond.</translation>
    </message>
    <message>
        <source>%1 % of the walkable area known to %2 %3</source>
        <translation>%1 % van het beloopbare gebied bekend tot op %2 %3</translation>
    </message>
    <message>
        <source>The map confidence appears after the first 3 cells (%1).</source>
        <translation>De kaartbetrouwbaarheid verschijnt na de eerste 3 cellen (%1).</translation>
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
        <translation>leeg</translation>
    </message>
    <message>
        <source>capturing</source>
        <translation>wordt vastgelegd</translation>
    </message>
    <message>
        <source>done</source>
        <translation>klaar</translation>
    </message>
    <message>
        <source>warned</source>
        <translation>met waarschuwing</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>%1 is outside the survey area (no room there, or an obstacle).</source>
        <translation>%1 ligt buiten het opmetingsgebied (geen ruimte daar, of een obstakel).</translation>
    </message>
    <message>
        <source>Capturing %1: hold the sensor still.</source>
        <translation>%1 wordt vastgelegd: houd de sensor stil.</translation>
    </message>
    <message>
        <source>Capture cancelled; nothing was stored.</source>
        <translation>Vastleggen geannuleerd; er is niets opgeslagen.</translation>
    </message>
    <message>
        <source>The capture at %1 could not be stored.</source>
        <translation>De vastlegging op %1 kon niet worden opgeslagen.</translation>
    </message>
    <message>
        <source>Captured %1: F = %2 µT, largest sd %3 µT.</source>
        <translation>%1 vastgelegd: F = %2 µT, grootste sd %3 µT.</translation>
    </message>
    <message>
        <source>Unstable capture at %1: the sd of %2 is %3 µT (limit %4 µT). The sensor moved or something interfered; re-capture the cell.</source>
        <translation>Instabiele vastlegging op %1: de sd van %2 is %3 µT (grens %4 µT). De sensor bewoog of er was storing; leg de cel opnieuw vast.</translation>
    </message>
    <message>
        <source>Capture at %1 abandoned: %2 Nothing was stored; it restarts when the sensor streams again.</source>
        <translation>Vastlegging op %1 afgebroken: %2 Er is niets opgeslagen; ze wordt hervat zodra de sensor weer streamt.</translation>
    </message>
    <message>
        <source>The sensor is back: resuming the capture at %1.</source>
        <translation>De sensor is terug: de vastlegging op %1 wordt hervat.</translation>
    </message>
    <message>
        <source>%1 of %2 cells (%3 %)</source>
        <translation>%1 van %2 cellen (%3 %)</translation>
    </message>
    <message numerus="yes">
        <source>, %n unstable</source>
        <translation>
            <numerusform>, %n instabiel</numerusform>
            <numerusform>, %n instabiel</numerusform>
        </translation>
    </message>
    <message>
        <source>Survey complete</source>
        <translation>Opmeting voltooid</translation>
    </message>
    <message>
        <source> (capture time only)</source>
        <translation> (alleen vastlegtijd)</translation>
    </message>
    <message>
        <source>Time left: unknown until two cells are captured</source>
        <translation>Resterende tijd: onbekend tot twee cellen zijn vastgelegd</translation>
    </message>
    <message numerus="yes">
        <source>About %n s left</source>
        <translation>
            <numerusform>Nog ongeveer %n s</numerusform>
            <numerusform>Nog ongeveer %n s</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>About %n min left</source>
        <translation>
            <numerusform>Nog ongeveer %n min</numerusform>
            <numerusform>Nog ongeveer %n min</numerusform>
        </translation>
    </message>
    <message>
        <source>About %1 h %2 min left</source>
        <translation>Nog ongeveer %1 h %2 min</translation>
    </message>
</context>
<context>
    <name>lodestone::models::SurveyWalkModel</name>
    <message>
        <source>The sensor stopped during the walk: finish it to keep what was recorded, or cancel.</source>
        <translation>De sensor is tijdens de meetloop gestopt: voltooi hem om te behouden wat is opgenomen, of annuleer.</translation>
    </message>
    <message>
        <source>Walk cancelled: another site was chosen.</source>
        <translation>Meetloop geannuleerd: er is een andere locatie gekozen.</translation>
    </message>
    <message>
        <source>A walk is already being recorded.</source>
        <translation>Er wordt al een meetloop opgenomen.</translation>
    </message>
    <message>
        <source>There is no site to walk in.</source>
        <translation>Er is geen locatie om in te lopen.</translation>
    </message>
    <message>
        <source>No sensor is streaming: connect one on the Sensor page.</source>
        <translation>Er streamt geen sensor: verbind er een op de pagina Sensor.</translation>
    </message>
    <message>
        <source>Walk %1</source>
        <translation>Meetloop %1</translation>
    </message>
    <message>
        <source>Recording a walk: click the plan where you are each time you pass a landmark.</source>
        <translation>Meetloop wordt opgenomen: klik op de plattegrond waar u bent telkens als u een herkenningspunt passeert.</translation>
    </message>
    <message>
        <source>No sample yet: wait for the sensor.</source>
        <translation>Nog geen sample: wacht op de sensor.</translation>
    </message>
    <message>
        <source>No walk is being recorded.</source>
        <translation>Er wordt geen meetloop opgenomen.</translation>
    </message>
    <message>
        <source>The walk needs at least two waypoints to place its samples; it was not stored.</source>
        <translation>De meetloop heeft minstens twee waypoints nodig om zijn samples te plaatsen; hij is niet opgeslagen.</translation>
    </message>
    <message numerus="yes">
        <source>Walk stored: %n samples.</source>
        <translation>
            <numerusform>Meetloop opgeslagen: %n sample.</numerusform>
            <numerusform>Meetloop opgeslagen: %n samples.</numerusform>
        </translation>
    </message>
    <message>
        <source>This site has no walks to bin.</source>
        <translation>Deze locatie heeft geen meetlopen om in te delen.</translation>
    </message>
    <message numerus="yes">
        <source>Bin %n walk(s)</source>
        <translation>
            <numerusform>%n meetloop indelen</numerusform>
            <numerusform>%n meetlopen indelen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Binned %n walk(s): </source>
        <translation>
            <numerusform>%n meetloop ingedeeld: </numerusform>
            <numerusform>%n meetlopen ingedeeld: </numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n new fingerprint(s)</source>
        <translation>
            <numerusform>%n nieuwe vingerafdruk</numerusform>
            <numerusform>%n nieuwe vingerafdrukken</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n cell(s) already captured kept</source>
        <translation>
            <numerusform>, %n al vastgelegde cel behouden</numerusform>
            <numerusform>, %n al vastgelegde cellen behouden</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>lodestone::report</name>
    <message>
        <source>Error [m]</source>
        <translation>Fout [m]</translation>
    </message>
    <message>
        <source>Test positions [%]</source>
        <translation>Testposities [%]</translation>
    </message>
    <message>
        <source>Properties</source>
        <translation>Eigenschappen</translation>
    </message>
    <message>
        <source>sigma %1 µT, protocol %2, estimate %3, database %4 (%5 fingerprints)</source>
        <translation>sigma %1 µT, protocol %2, schatting %3, database %4 (%5 vingerafdrukken)</translation>
    </message>
    <message>
        <source>%1, room known</source>
        <translation>%1, ruimte bekend</translation>
    </message>
    <message>
        <source>Distance along the route [m]</source>
        <translation>Afstand langs de route [m]</translation>
    </message>
    <message>
        <source>%1 [µT]</source>
        <translation>%1 [µT]</translation>
    </message>
    <message>
        <source>route</source>
        <translation>route</translation>
    </message>
    <message>
        <source>fingerprint</source>
        <translation>vingerafdruk</translation>
    </message>
    <message>
        <source>%1, %2: room unknown</source>
        <translation>%1, %2: ruimte onbekend</translation>
    </message>
    <message>
        <source>%1: room known</source>
        <translation>%1: ruimte bekend</translation>
    </message>
    <message>
        <source>Lodestone evaluation report</source>
        <translation>Lodestone-evaluatierapport</translation>
    </message>
    <message>
        <source>Project: %1</source>
        <translation>Project: %1</translation>
    </message>
    <message>
        <source>(unnamed)</source>
        <translation>(naamloos)</translation>
    </message>
    <message>
        <source>Algorithm 1 with the Gaussian kernel exp(-(z - z_db)^2 / (2 sigma^2)); sigma %1 µT; feasibility protocol %2 (%3); estimate %4; route points every %5.</source>
        <translation>Algoritme 1 met de Gaussische kern exp(-(z - z_db)^2 / (2 sigma^2)); sigma %1 µT; haalbaarheidsprotocol %2 (%3); schatting %4; routepunten elke %5.</translation>
    </message>
    <message>
        <source>each test fingerprint left out of the database</source>
        <translation>elke testvingerafdruk weggelaten uit de database</translation>
    </message>
    <message>
        <source>each test fingerprint kept in the database, as the paper</source>
        <translation>elke testvingerafdruk in de database behouden, zoals in het artikel</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>sample</source>
        <translation>sample</translation>
    </message>
    <message>
        <source>Site %1</source>
        <translation>Locatie %1</translation>
    </message>
    <message>
        <source>%1 fingerprints in %2 rooms; H and Z are %3.</source>
        <translation>%1 vingerafdrukken in %2 ruimten; H en Z zijn %3.</translation>
    </message>
    <message>
        <source>tilt-compensated</source>
        <translation>kantelgecompenseerd</translation>
    </message>
    <message>
        <source>in the sensor frame (H&apos;, Z&apos;)</source>
        <translation>in het sensorframe (H&apos;, Z&apos;)</translation>
    </message>
    <message>
        <source>%1: F cell map</source>
        <translation>%1: F-celkaart</translation>
    </message>
    <message>
        <source>Figure %1. Heatmap of F [µT], database %2 (%3 fingerprints), slashed cells unsurveyed.</source>
        <translation>Figuur %1. Heatmap van F [µT], database %2 (%3 vingerafdrukken), gearceerde cellen niet opgemeten.</translation>
    </message>
    <message>
        <source>No Table X for %1: %2.</source>
        <translation>Geen tabel X voor %1: %2.</translation>
    </message>
    <message>
        <source>Table X</source>
        <translation>Tabel X</translation>
    </message>
    <message>
        <source>Table IX</source>
        <translation>Tabel IX</translation>
    </message>
    <message>
        <source>room known</source>
        <translation>ruimte bekend</translation>
    </message>
    <message>
        <source>room unknown</source>
        <translation>ruimte onbekend</translation>
    </message>
    <message>
        <source>%1. %2, %3: components F | %4 | %5; %6.</source>
        <translation>%1. %2, %3: componenten F | %4 | %5; %6.</translation>
    </message>
    <message>
        <source>CDF of the error, %1, %2</source>
        <translation>CDF van de fout, %1, %2</translation>
    </message>
    <message>
        <source>Figure %1. Cumulative distribution of the error (%2, %3): green F, blue %4, red %5; %6.</source>
        <translation>Figuur %1. Cumulatieve verdeling van de fout (%2, %3): groen F, blauw %4, rood %5; %6.</translation>
    </message>
    <message>
        <source>route %1, sigma %2 µT, estimate %3, points every %4, database %5 (%6 fingerprints)</source>
        <translation>route %1, sigma %2 µT, schatting %3, punten elke %4, database %5 (%6 vingerafdrukken)</translation>
    </message>
    <message>
        <source>room known, %1</source>
        <translation>ruimte bekend, %1</translation>
    </message>
    <message>
        <source>global, %1</source>
        <translation>globaal, %1</translation>
    </message>
    <message>
        <source>Global</source>
        <translation>Globaal</translation>
    </message>
    <message>
        <source>Room known</source>
        <translation>Ruimte bekend</translation>
    </message>
    <message>
        <source>Table XI. Route estimation, %1.</source>
        <translation>Tabel XI. Routeschatting, %1.</translation>
    </message>
    <message>
        <source>CDF of the route error, %1</source>
        <translation>CDF van de routefout, %1</translation>
    </message>
    <message>
        <source>Figure %1. Cumulative distribution of the route error; solid global, dashed room known; %2.</source>
        <translation>Figuur %1. Cumulatieve verdeling van de routefout; doorgetrokken globaal, gestreept ruimte bekend; %2.</translation>
    </message>
    <message>
        <source>Figure %1. True route (blue) and estimated route (green) over the F map, for the component set with the lowest global mean error (named above the maps); left room unknown, right room known; %2.</source>
        <translation>Figuur %1. Werkelijke route (blauw) en geschatte route (groen) over de F-kaart, voor de componentenset met de laagste globale gemiddelde fout (boven de kaarten vermeld); links ruimte onbekend, rechts ruimte bekend; %2.</translation>
    </message>
    <message>
        <source>correlation route vs fingerprint: X&apos; %1, Y&apos; %2, Z&apos; %3, F %4; mean of X&apos;, Y&apos;, Z&apos; %5 (the paper: 0.93); %6 route points within one grid cell of a fingerprint, %7 farther</source>
        <translation>correlatie route vs. vingerafdruk: X&apos; %1, Y&apos; %2, Z&apos; %3, F %4; gemiddelde van X&apos;, Y&apos;, Z&apos; %5 (het artikel: 0,93); %6 routepunten binnen één rastercel van een vingerafdruk, %7 verder weg</translation>
    </message>
    <message>
        <source>%1 along %2 and at the same fingerprints</source>
        <translation>%1 langs %2 en bij dezelfde vingerafdrukken</translation>
    </message>
    <message>
        <source>Figure %1. %2 along the route and the fingerprint at the same positions; %3; %4.</source>
        <translation>Figuur %1. %2 langs de route en de vingerafdruk op dezelfde posities; %3; %4.</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>kan %1 niet schrijven: %2</translation>
    </message>
    <message>
        <source>writing %1 failed</source>
        <translation>schrijven van %1 mislukt</translation>
    </message>
    <message>
        <source>%1 fingerprints in 1 room; H and Z are %2.</source>
        <translation>%1 vingerafdrukken in 1 ruimte; H en Z zijn %2.</translation>
    </message>
    <message>
        <source>%1 fingerprints, no rooms marked; H and Z are %2.</source>
        <translation>%1 vingerafdrukken, geen ruimten gemarkeerd; H en Z zijn %2.</translation>
    </message>
    <message>
        <source>steps detected on the walk&apos;s accelerometer (PDR)</source>
        <translation>stappen herkend op de versnellingsmeter van de meetloop (PDR)</translation>
    </message>
    <message>
        <source>simulated from the ground truth with drift (truth-noise)</source>
        <translation>gesimuleerd uit de grondwaarheid met drift (truth-noise)</translation>
    </message>
    <message>
        <source>Tracking</source>
        <translation>Tracking</translation>
    </message>
    <message>
        <source>Dead reckoning</source>
        <translation>Gegist bestek</translation>
    </message>
    <message>
        <source>Tracking of route %1: particle filter on the F map (%2) from the true start, odometry %3; %4 lost events; errors every 1 s, beside the odometry alone.</source>
        <translation>Tracking van route %1: deeltjesfilter op de F-kaart (%2) vanaf het echte begin, odometrie %3; %4 keer verloren; fouten elke 1 s, naast de odometrie alleen.</translation>
    </message>
    <message>
        <source>Route %1 not tracked: %2</source>
        <translation>Route %1 niet gevolgd: %2</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors</name>
    <message>
        <source>Unknown option &apos;%1&apos; for a %2: source (known: %3).</source>
        <translation>Onbekende optie &apos;%1&apos; voor een %2:-bron (bekend: %3).</translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; must be a number from %3 to %4.</source>
        <translation>&apos;%1=%2&apos; moet een getal van %3 tot %4 zijn.</translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; needs three value indices, like %1=0,1,2.</source>
        <translation>&apos;%1=%2&apos; vereist drie waarde-indices, zoals %1=0,1,2.</translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; is not a UUID.</source>
        <translation>&apos;%1=%2&apos; is geen UUID.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; applies only with protocol=shimmer3.</source>
        <translation>&apos;%1&apos; geldt alleen met protocol=shimmer3.</translation>
    </message>
    <message>
        <source>&apos;calibration=%1&apos;: use device or datasheet.</source>
        <translation>&apos;calibration=%1&apos;: gebruik device of datasheet.</translation>
    </message>
    <message>
        <source>protocol=%1 is a BLE profile; use a ble: source.</source>
        <translation>protocol=%1 is een BLE-profiel; gebruik een ble:-bron.</translation>
    </message>
    <message>
        <source>profile=gatt needs the notify characteristic: char=UUID.</source>
        <translation>profile=gatt vereist het notify-kenmerk: char=UUID.</translation>
    </message>
    <message>
        <source>&apos;type=%1&apos;: use float32, int16, uint16 or int32.</source>
        <translation>&apos;type=%1&apos;: gebruik float32, int16, uint16 of int32.</translation>
    </message>
    <message>
        <source>&apos;unit=%1&apos; is not a magnetometer unit (ut, nt, gauss, mg, counts).</source>
        <translation>&apos;unit=%1&apos; is geen magnetometereenheid (ut, nt, gauss, mg, counts).</translation>
    </message>
    <message>
        <source>&apos;accel_unit=%1&apos;: use g or ms2.</source>
        <translation>&apos;accel_unit=%1&apos;: gebruik g of ms2.</translation>
    </message>
    <message>
        <source>The Nordic UART Service carries text lines: use a line protocol (motioncal, vectornav, xyz, numeric) or auto.</source>
        <translation>De Nordic UART Service draagt tekstregels: gebruik een regelprotocol (motioncal, vectornav, xyz, numeric) of auto.</translation>
    </message>
    <message>
        <source>Unknown BLE profile &apos;%1&apos; (thingy52, nus, sciencejournal, gatt).</source>
        <translation>Onbekend BLE-profiel &apos;%1&apos; (thingy52, nus, sciencejournal, gatt).</translation>
    </message>
    <message>
        <source>&apos;random=%1&apos;: use 1 or 0.</source>
        <translation>&apos;random=%1&apos;: gebruik 1 of 0.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a Bluetooth address (expected AA:BB:CC:DD:EE:FF).</source>
        <translation>&apos;%1&apos; is geen Bluetooth-adres (verwacht AA:BB:CC:DD:EE:FF).</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a Bluetooth source.</source>
        <translation>&apos;%1&apos; is geen Bluetooth-bron.</translation>
    </message>
    <message>
        <source>Protocol options rejected: %1</source>
        <translation>Protocolopties geweigerd: %1</translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; is not a number.</source>
        <translation>&apos;%1=%2&apos; is geen getal.</translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; needs three column numbers from 0 to %3, like %1=0,1,2.</source>
        <translation>&apos;%1=%2&apos; vereist drie kolomnummers van 0 tot %3, zoals %1=0,1,2.</translation>
    </message>
    <message>
        <source>Unknown protocol &apos;%1&apos; (motioncal, vectornav, xyz, numeric, shimmer3, or auto).</source>
        <translation>Onbekend protocol &apos;%1&apos; (motioncal, vectornav, xyz, numeric, shimmer3 of auto).</translation>
    </message>
    <message>
        <source>&apos;%1&apos; applies only with protocol=%2.</source>
        <translation>&apos;%1&apos; geldt alleen met protocol=%2.</translation>
    </message>
    <message>
        <source>&apos;counts_per_ut&apos; must be positive.</source>
        <translation>&apos;counts_per_ut&apos; moet positief zijn.</translation>
    </message>
    <message>
        <source>&apos;sep=%1&apos;: use auto, comma, semicolon, tab or space.</source>
        <translation>&apos;sep=%1&apos;: gebruik auto, comma, semicolon, tab of space.</translation>
    </message>
    <message>
        <source>&apos;lines=%1&apos;: use raw, uni or auto.</source>
        <translation>&apos;lines=%1&apos;: gebruik raw, uni of auto.</translation>
    </message>
    <message>
        <source>&apos;checksum=%1&apos;: use required or optional.</source>
        <translation>&apos;checksum=%1&apos;: gebruik required of optional.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a source URI: it needs a scheme (serial:, bt:, ble:, replay:, sim:).</source>
        <translation>&apos;%1&apos; is geen bron-URI: er is een schema nodig (serial:, bt:, ble:, replay:, sim:).</translation>
    </message>
    <message>
        <source>Option &apos;%1&apos; needs the form key=value.</source>
        <translation>Optie &apos;%1&apos; moet de vorm key=value hebben.</translation>
    </message>
    <message>
        <source>Option &apos;%1&apos; is given twice.</source>
        <translation>Optie &apos;%1&apos; is twee keer opgegeven.</translation>
    </message>
    <message>
        <source>A serial: source needs a device path, like serial:/dev/ttyUSB0.</source>
        <translation>Een serial:-bron vereist een apparaatpad, zoals serial:/dev/ttyUSB0.</translation>
    </message>
    <message>
        <source>&apos;baud=%1&apos; is not a baud rate.</source>
        <translation>&apos;baud=%1&apos; is geen baudrate.</translation>
    </message>
    <message>
        <source>A bt: source needs a device address, like bt:00:11:22:33:44:55.</source>
        <translation>Een bt:-bron vereist een apparaatadres, zoals bt:00:11:22:33:44:55.</translation>
    </message>
    <message>
        <source>A ble: source needs a device address, like ble:C0:11:22:33:44:55.</source>
        <translation>Een ble:-bron vereist een apparaatadres, zoals ble:C0:11:22:33:44:55.</translation>
    </message>
    <message>
        <source>A replay: source needs a file, like replay:walk.csv.</source>
        <translation>Een replay:-bron vereist een bestand, zoals replay:walk.csv.</translation>
    </message>
    <message>
        <source>&apos;speed&apos; must be 0 (as fast as possible) or positive.</source>
        <translation>&apos;speed&apos; moet 0 (zo snel mogelijk) of positief zijn.</translation>
    </message>
    <message>
        <source>The simulator knows one site: use sim:demo.</source>
        <translation>De simulator kent één locatie: gebruik sim:demo.</translation>
    </message>
    <message>
        <source>&apos;rate&apos; must be in (0, 1000] Hz.</source>
        <translation>&apos;rate&apos; moet in (0, 1000] Hz liggen.</translation>
    </message>
    <message>
        <source>&apos;noise&apos; must not be negative.</source>
        <translation>&apos;noise&apos; mag niet negatief zijn.</translation>
    </message>
    <message>
        <source>&apos;seed&apos; must be a whole number.</source>
        <translation>&apos;seed&apos; moet een geheel getal zijn.</translation>
    </message>
    <message>
        <source>&apos;offset&apos; needs three values in uT, like offset=10,-5,3.</source>
        <translation>&apos;offset&apos; vereist drie waarden in uT, zoals offset=10,-5,3.</translation>
    </message>
    <message>
        <source>Unknown source scheme &apos;%1:&apos; (serial:, bt:, ble:, replay:, sim:).</source>
        <translation>Onbekend bronschema &apos;%1:&apos; (serial:, bt:, ble:, replay:, sim:).</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::BleSource</name>
    <message>
        <source>No BLE connection to %1 within %2 s. Is it switched on and in range?</source>
        <translation>Geen BLE-verbinding met %1 binnen %2 s. Staat het aan en is het binnen bereik?</translation>
    </message>
    <message>
        <source>BLE device %1 is not known to this computer. Scan for it first.</source>
        <translation>BLE-apparaat %1 is niet bekend bij deze computer. Zoek er eerst naar.</translation>
    </message>
    <message>
        <source>No usable Bluetooth adapter (is Bluetooth on?).</source>
        <translation>Geen bruikbare Bluetooth-adapter (staat Bluetooth aan?).</translation>
    </message>
    <message>
        <source>Could not connect to %1 (out of range, switched off, connected to another host, or Bluetooth is off).</source>
        <translation>Kon geen verbinding maken met %1 (buiten bereik, uitgeschakeld, verbonden met een andere host, of Bluetooth staat uit).</translation>
    </message>
    <message>
        <source>%1 closed the connection.</source>
        <translation>%1 heeft de verbinding gesloten.</translation>
    </message>
    <message>
        <source>%1 refused access (pairing needed?).</source>
        <translation>%1 weigerde toegang (koppelen nodig?).</translation>
    </message>
    <message>
        <source>Lodestone is not allowed to use Bluetooth.</source>
        <translation>Lodestone mag Bluetooth niet gebruiken.</translation>
    </message>
    <message>
        <source>The BLE connection to %1 failed.</source>
        <translation>De BLE-verbinding met %1 is mislukt.</translation>
    </message>
    <message>
        <source>(Detail: %1)</source>
        <translation>(Detail: %1)</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a Bluetooth address (expected AA:BB:CC:DD:EE:FF).</source>
        <translation>&quot;%1&quot; is geen Bluetooth-adres (verwacht AA:BB:CC:DD:EE:FF).</translation>
    </message>
    <message>
        <source>%1 has no service %2. Is it the right device and profile?</source>
        <translation>%1 heeft geen service %2. Is het het juiste apparaat en profiel?</translation>
    </message>
    <message>
        <source>No service of %1 has the characteristic %2.</source>
        <translation>Geen enkele service van %1 heeft het kenmerk %2.</translation>
    </message>
    <message>
        <source>The service %1 of %2 has no characteristic %3.</source>
        <translation>De service %1 van %2 heeft geen kenmerk %3.</translation>
    </message>
    <message>
        <source>The characteristic %1 of %2 cannot notify.</source>
        <translation>Het kenmerk %1 van %2 kan geen meldingen sturen.</translation>
    </message>
    <message>
        <source>%1 has no writable motion configuration; its raw-data rate is left as it is.</source>
        <translation>%1 heeft geen beschrijfbare bewegingsconfiguratie; de frequentie van de ruwe gegevens blijft ongewijzigd.</translation>
    </message>
    <message>
        <source>Enabling notifications on %1 reported an error; waiting for data anyway.</source>
        <translation>Het inschakelen van meldingen op %1 gaf een fout; toch wordt op gegevens gewacht.</translation>
    </message>
    <message>
        <source>Writing to %1 failed.</source>
        <translation>Schrijven naar %1 mislukt.</translation>
    </message>
    <message>
        <source>Service discovery on %1 failed.</source>
        <translation>Servicedetectie op %1 mislukt.</translation>
    </message>
    <message>
        <source>%1 disconnected during service discovery.</source>
        <translation>De verbinding met %1 is verbroken tijdens de servicedetectie.</translation>
    </message>
    <message>
        <source>Lost the BLE connection to %1.</source>
        <translation>BLE-verbinding met %1 verloren.</translation>
    </message>
    <message numerus="yes">
        <source>Gave up after %n reconnection attempt(s).</source>
        <translation>
            <numerusform>Opgegeven na %n herverbindingspoging.</numerusform>
            <numerusform>Opgegeven na %n herverbindingspogingen.</numerusform>
        </translation>
    </message>
    <message>
        <source>Reconnecting in %1 s (attempt %2).</source>
        <translation>Opnieuw verbinden over %1 s (poging %2).</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::BluetoothClassicSource</name>
    <message>
        <source>Bluetooth device %1 is not known to this computer. Pair it first (`bluetoothctl pair %1`) or scan for it.</source>
        <translation>Bluetooth-apparaat %1 is niet bekend bij deze computer. Koppel het eerst (`bluetoothctl pair %1`) of zoek ernaar.</translation>
    </message>
    <message>
        <source>%1 offers no serial port (SPP) service.</source>
        <translation>%1 biedt geen seriële-poortservice (SPP).</translation>
    </message>
    <message>
        <source>%1 closed the connection.</source>
        <translation>%1 heeft de verbinding gesloten.</translation>
    </message>
    <message>
        <source>The Bluetooth link to %1 failed (out of range or switched off?).</source>
        <translation>De Bluetooth-verbinding met %1 is mislukt (buiten bereik of uitgeschakeld?).</translation>
    </message>
    <message>
        <source>Lodestone is not allowed to use Bluetooth.</source>
        <translation>Lodestone mag Bluetooth niet gebruiken.</translation>
    </message>
    <message>
        <source>This system does not support RFCOMM connections.</source>
        <translation>Dit systeem ondersteunt geen RFCOMM-verbindingen.</translation>
    </message>
    <message>
        <source>Could not connect to %1 over Bluetooth.</source>
        <translation>Kon via Bluetooth geen verbinding maken met %1.</translation>
    </message>
    <message>
        <source>(Detail: %1)</source>
        <translation>(Detail: %1)</translation>
    </message>
    <message>
        <source>stop streaming</source>
        <translation>streamen stoppen</translation>
    </message>
    <message>
        <source>inquiry</source>
        <translation>inquiry</translation>
    </message>
    <message>
        <source>set sensors</source>
        <translation>sensoren instellen</translation>
    </message>
    <message>
        <source>set sampling rate</source>
        <translation>samplefrequentie instellen</translation>
    </message>
    <message>
        <source>calibration read-out</source>
        <translation>kalibratie uitlezen</translation>
    </message>
    <message>
        <source>start streaming</source>
        <translation>streamen starten</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a Bluetooth address (expected AA:BB:CC:DD:EE:FF).</source>
        <translation>&quot;%1&quot; is geen Bluetooth-adres (verwacht AA:BB:CC:DD:EE:FF).</translation>
    </message>
    <message>
        <source>%1 did not answer the Shimmer3 &quot;%2&quot; command within %3 s. Is it a Shimmer3 with BtStream firmware (protocol=shimmer3)?</source>
        <translation>%1 antwoordde niet binnen %3 s op de Shimmer3-opdracht &quot;%2&quot;. Is het een Shimmer3 met BtStream-firmware (protocol=shimmer3)?</translation>
    </message>
    <message>
        <source>No connection to %1 within %2 s. Is it switched on, in range and paired?</source>
        <translation>Geen verbinding met %1 binnen %2 s. Staat het aan, is het binnen bereik en gekoppeld?</translation>
    </message>
    <message>
        <source>Lost the Bluetooth connection to %1.</source>
        <translation>Bluetooth-verbinding met %1 verloren.</translation>
    </message>
    <message numerus="yes">
        <source>Gave up after %n reconnection attempt(s).</source>
        <translation>
            <numerusform>Opgegeven na %n herverbindingspoging.</numerusform>
            <numerusform>Opgegeven na %n herverbindingspogingen.</numerusform>
        </translation>
    </message>
    <message>
        <source>Reconnecting in %1 s (attempt %2).</source>
        <translation>Opnieuw verbinden over %1 s (poging %2).</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::BluetoothScanner</name>
    <message>
        <source>Bluetooth is off. Turn it on (system settings, or `bluetoothctl power on`) and scan again.</source>
        <translation>Bluetooth staat uit. Zet het aan (systeeminstellingen, of `bluetoothctl power on`) en zoek opnieuw.</translation>
    </message>
    <message>
        <source>No Bluetooth adapter found. Plug one in, or check that it is not blocked (`rfkill list`).</source>
        <translation>Geen Bluetooth-adapter gevonden. Sluit er een aan, of controleer of hij niet geblokkeerd is (`rfkill list`).</translation>
    </message>
    <message>
        <source>Cannot talk to the Bluetooth service. Check that bluetoothd is running (`systemctl status bluetooth`).</source>
        <translation>Kan niet communiceren met de Bluetooth-service. Controleer of bluetoothd draait (`systemctl status bluetooth`).</translation>
    </message>
    <message>
        <source>Lodestone is not allowed to use Bluetooth. Grant the Bluetooth permission and scan again.</source>
        <translation>Lodestone mag Bluetooth niet gebruiken. Verleen de Bluetooth-toestemming en zoek opnieuw.</translation>
    </message>
    <message>
        <source>Bluetooth scanning needs the location service, which is off.</source>
        <translation>Zoeken naar Bluetooth-apparaten vereist de locatievoorziening, en die staat uit.</translation>
    </message>
    <message>
        <source>Bluetooth discovery is not supported on this system.</source>
        <translation>Bluetooth-detectie wordt op dit systeem niet ondersteund.</translation>
    </message>
    <message>
        <source>Bluetooth discovery failed.</source>
        <translation>Bluetooth-detectie mislukt.</translation>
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
        <translation>Geen bekend sensorprotocol in de eerste %1 bytes (%2). Controleer de baudrate, of kies het protocol handmatig.</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::RawLogRecorder</name>
    <message>
        <source>There is no source to record.</source>
        <translation>Er is geen bron om op te nemen.</translation>
    </message>
    <message>
        <source>Cannot write %1: the folder %2 does not exist or is not writable.</source>
        <translation>Kan %1 niet schrijven: de map %2 bestaat niet of is niet beschrijfbaar.</translation>
    </message>
    <message>
        <source>Recording stopped: %1</source>
        <translation>Opname gestopt: %1</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::ReplaySource</name>
    <message numerus="yes">
        <source>%n bad line(s) skipped; the first, line %1: %2</source>
        <translation>
            <numerusform>%n slechte regel overgeslagen; de eerste, regel %1: %2</numerusform>
            <numerusform>%n slechte regels overgeslagen; de eerste, regel %1: %2</numerusform>
        </translation>
    </message>
    <message>
        <source>the unfinished last line was dropped</source>
        <translation>de onvoltooide laatste regel is weggelaten</translation>
    </message>
    <message>
        <source>%1 holds no samples to replay.</source>
        <translation>%1 bevat geen samples om af te spelen.</translation>
    </message>
    <message>
        <source>The walk &quot;%1&quot; has no samples to replay.</source>
        <translation>De meetloop &quot;%1&quot; heeft geen samples om af te spelen.</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::SampleSource</name>
    <message>
        <source>Disconnected</source>
        <translation>Verbinding verbroken</translation>
    </message>
    <message>
        <source>Connecting</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Streaming</source>
        <translation>Streamt</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Fout</translation>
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
        <translation>%1 accepteert geen %2 baud: %3</translation>
    </message>
    <message>
        <source>cannot set %1 baud 8N1: %2</source>
        <translation>kan %1 baud 8N1 niet instellen: %2</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>Kan %1 niet openen: %2</translation>
    </message>
    <message>
        <source>the device stopped answering reads</source>
        <translation>het apparaat reageert niet meer op leesopdrachten</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1 disconnected: %2</source>
        <translation>Verbinding met %1 verbroken: %2</translation>
    </message>
    <message>
        <source>%1 disconnected (%2); reconnecting.</source>
        <translation>Verbinding met %1 verbroken (%2); opnieuw verbinden.</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::SimulatedSource</name>
    <message>
        <source>The simulated sensor needs a positive sample rate.</source>
        <translation>De gesimuleerde sensor vereist een positieve samplefrequentie.</translation>
    </message>
    <message>
        <source>A simulated path needs at least one point and a positive speed.</source>
        <translation>Een gesimuleerd pad vereist minstens één punt en een positieve snelheid.</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Geomagnetic indoor surveying and localization</source>
        <translation>Geomagnetische opmeting en lokalisatie binnenshuis</translation>
    </message>
    <message>
        <source>Interface language: en, nl, fr or de (default: the system&apos;s)</source>
        <translation>Interfacetaal: en, nl, fr of de (standaard: die van het systeem)</translation>
    </message>
    <message>
        <source>Project file to open (default: the demo site)</source>
        <translation>Te openen projectbestand (standaard: de demolocatie)</translation>
    </message>
    <message>
        <source>Cannot open project</source>
        <translation>Kan project niet openen</translation>
    </message>
    <message>
        <source>Showing the built-in demo site instead.</source>
        <translation>In plaats daarvan wordt de ingebouwde demolocatie getoond.</translation>
    </message>
</context>
</TS>
