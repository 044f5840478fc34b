<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>HeatmapExport</name>
    <message>
        <source>%1 could not be written (check the folder exists and is writable).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lodestone projects (*.lodestone);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Auto (detect from the first lines)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shimmer3 (BtStream)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MotionCal / Adafruit (Raw:, Uni:)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>VectorNav $VNYMR</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Labelled X: Y: Z: lines</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Numeric columns (uT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Static test (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ReframeSiteCommand</name>
    <message>
        <source>The new plan frame could not be recorded completely.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Survey</name>
    <message>
        <source>(%1, %2) m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re-capture %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete fingerprint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record walk %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::CalibrationCoverageView</name>
    <message>
        <source>Coverage: %1 of %2 sphere regions filled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coverage: %1 of %2 circle sectors filled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>longitude 0°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>360°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>top row: field along +z&apos;, bottom: −z&apos;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::CalibrationLightsView</name>
    <message>
        <source>(good &lt; %1 %)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Acceptable: all four metrics good</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not acceptable yet</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::CalibrationPage</name>
    <message>
        <source>%1. %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quality</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the soft-iron matrix for compass headings only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Survey and localization data always get the hard-iron correction only: the building&apos;s soft-iron distortions are what localization measures.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Review</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back to rotating</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Send calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor: %1 (%2)%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, calibrated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, not calibrated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No sensor connected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Store this calibration in the device (MotionCal firmware)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only MotionCal-firmware devices can store a calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No fit yet: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The fit appears here after rotating.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown (rotation axis)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Model:&lt;/b&gt; %1 (%2 samples)&lt;br&gt;&lt;i&gt;%3&lt;/i&gt;&lt;br&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Offset (µT):&lt;/b&gt; x&apos; %1, y&apos; %2, z&apos; %3&lt;br&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Field:&lt;/b&gt; %1 µT&lt;br&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Soft-iron matrix:&lt;/b&gt;&lt;br&gt;&lt;tt&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Residuals:&lt;/b&gt; RMS %1 µT (fit error %2 %)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, max %1 µT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;b&gt;Not acceptable:&lt;/b&gt; %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;b&gt;Saved&lt;/b&gt; to the project and this sensor&apos;s settings.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::CalibrationProjectionView</name>
    <message>
        <source>%1 – %2 plane</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (µT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>after calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>before (raw)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>raw samples</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::ErrorCdfChart</name>
    <message>
        <source>Cumulative distribution of the localization error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Test positions [%]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::EvaluationPage</name>
    <message>
        <source>Localization accuracy (paper, Tables IX–X)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Field variation over the site (Tables VII–VIII)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leave one out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Include self (paper)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leave one out: each test fingerprint is removed from the database it is located against.
Include self: it stays in, as in the paper&apos;s feasibility tests.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Room known</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compare only with fingerprints in the test position&apos;s room (Table X)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Standard deviation of the measurement model&apos;s Gaussian kernel (paper, Sec. III-A: 2 µT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protocol:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>σ:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 test positions; estimate: weighted mean of all fingerprint positions (paper, equation 8).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::FloorPlanPage</name>
    <message>
        <source>Move the mouse over the plan to read the field; drag to pan, wheel to zoom.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cells</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interpolated (IDW)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cells: each fingerprint fills its grid cell (paper, Figure 7).
Interpolated: inverse-distance weighting, never extrapolated past 2 m.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Auto range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Off: a fixed colour scale, to compare sites or surveys</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reverse colours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the whole site (or double-click the plan)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Component:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 cells changed by more than %3 %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark where each fingerprint was measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opacity of the field map over the plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show this survey minus another survey of the same site, per grid cell (paper, Figures 9–10)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cells whose change exceeds this are outlined in red</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export PNG…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the plan, the map, the legend and the scale bar as one image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export heatmap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot export the heatmap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map opacity:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compare with:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>— (field map)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove this obstacle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove room %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 minus %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>difference per cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cell map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>interpolated (IDW)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — %2, %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x %1 m, y %2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> — %1 = %2 %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::FloorPlanTools</name>
    <message>
        <source>Import plan…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A PNG or JPEG image, or the first page of a PDF</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A PNG or JPEG image (this build cannot read PDF: export the page as PNG)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag to pan, wheel to zoom, double-click to fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click both ends of a long known distance, then type it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Origin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click the point that becomes x = 0, y = 0 (x right, y up)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Room</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click the corners of a room; Finish (or click the first corner) closes it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Obstacle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click two opposite corners of a cabinet or wardrobe: its cells are not surveyed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grid:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1 m (paper)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0.5 m (bedroom)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0.25 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Survey grid cell size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grid offset: where a cell corner lies, in site metres</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>offset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opacity of the floor plan image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finish room</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag to pan, wheel to zoom, double-click to fit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scale: click point %1 of 2 at the ends of a long wall or corridor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scale: type the measured distance and apply.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Origin: click the point that becomes x = 0, y = 0.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Room: %n corner(s) placed; click the first corner or Finish to close.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Obstacle: click one corner.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Obstacle: click the opposite corner.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click the two ends of the reference first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The two points are less than a pixel apart.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 px → %2 m/px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>under 5 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 % of the plan width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> — short reference (%1): one pixel of click error is %2 % of the scale; use a long wall.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan scale: %1 m/px (%2 px/m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Scale not set&lt;/b&gt;: use Scale before drawing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No plan image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import floor plan</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::FloorPlanView</name>
    <message>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::Language</name>
    <message>
        <source>System default</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::LocalizePage</name>
    <message>
        <source>log₁₀ posterior</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Posterior probability of each cell, log scale; cells below 10⁻¹⁰ are not drawn.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Active sensor: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Active sensor (connect one on the Sensor page)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulator walking “%1” at 1 m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulator standing at a clicked point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay of “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click the plan to place the simulated device.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag to pan, wheel to zoom, double-click to fit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Comparing %1.&lt;/b&gt; %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Any room</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No sensor is connected: connect one on the Sensor page first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the simulator holds the device level at a fixed heading, facing +y as in the survey</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>you declared the device held level facing +y, as in the survey</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restart</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Streaming from %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay finished (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The simulator reads the demo house&apos;s synthetic field; a replay plays a recorded walk of this site back with its ground truth.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1×</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>4×</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sample rate of the simulated magnetometer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the whole site (or double-click the plan)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Source:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rate:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>H, Z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>X&apos;, Y&apos;, Z&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Standard deviation of the measurement model (paper, Sec. III-A: 2 µT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restrict the estimate to one room when it is known (paper, Table X)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Orientation fixed as surveyed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The device is held level facing +y, as during the survey, so X&apos;, Y&apos;, Z&apos; can be compared directly.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weighted mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Best cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean of %1 best</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weighted mean of all cells (paper, equation (8)); the most probable cell; or the weighted mean of the best cells. An ambiguous posterior pulls the weighted mean towards the middle of the site.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Components:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimate:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>σ:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Room:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::LocalizeReadout</name>
    <message>
        <source>Position:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Best cell:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>95 % ellipse:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Database:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The fingerprints of the current site; choose the site in the tool bar.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Δ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The last reading and the best-matching cell of the database, in µT; the bold rows are the components being compared.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Now:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rate:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cost:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading vs database [µT]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error to the true position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Processing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>estimate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recent estimates</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>95 % uncertainty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>best cells</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>true position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>true track</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1, %n cell(s); comparing %2, σ %3 µT</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>%1 (%2 not localized)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 µs per sample</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Waiting for samples…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x %1, y %2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(%1, %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(%1, %2) in %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>semi-axes %1 × %2 m, %3°</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1 over %n sample(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>unknown: the source gives no true position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>⚠ Off the map: even the best match is %1 σ away. Outside the surveyed area, an uncalibrated sensor, or a changed room?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>✓ The reading fits the map: best match within %1 σ.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::MainWindow</name>
    <message>
        <source>Site</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Site: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Floor plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Survey</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Evaluation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Routes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Localize</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SLAM</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This build of Lodestone cannot read or write project files.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lodestone will use %1 the next time it starts.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save project as</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — Lodestone</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No site</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Site %1 — 1 fingerprint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Site %1 — %2 fingerprints</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::ReportPage</name>
    <message>
        <source>Leave one out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Include self (paper)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tables IX and X: whether each test fingerprint is left out of the database it is located against</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>every sample</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Table XI: one route point per interval</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Update report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export PDF…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protocol:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>σ:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Route points:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error CDF of:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Evaluating %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The project or a setting changed: press Update report.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Report of %n site(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source> and %n route(s).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Wrote %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrote %1 and %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export report as PDF</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot export the report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export report tables as CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::RoutesPage</name>
    <message>
        <source>route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fingerprint at the same position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance along the route [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Standard deviation of the measurement model&apos;s Gaussian kernel (paper, Sec. III-A: 2 µT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Route:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>σ:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map shows:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#143cdc&apos;&gt;━ true route&lt;/span&gt; &amp;nbsp; &lt;span style=&apos;color:#00a028&apos;&gt;━ estimated route&lt;/span&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Component:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Route estimation (paper, Table XI)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Field along the route and in the fingerprint map (Figure 15)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>True and estimated route (Figure 16)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>room known, %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>global, %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 [%2]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 along the route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No route point lies within %1 m of a fingerprint.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The route has no %1 readings.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correlation of %1: r = %2. Mean over X&apos;, Y&apos;, Z&apos;: %3 (the paper: 0.93). %4 route points matched to the fingerprint within %5 m, %6 farther left out.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::SensorConnectPanel</name>
    <message>
        <source>Serial port (USB)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bluetooth classic (SPP)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bluetooth Low Energy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay a recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulator (demo house)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The source as lodestone-cli --source takes it; you may edit it before connecting.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Source URI</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a device first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pick a listed port or type any device path, e.g. /dev/pts/3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Baud</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Looks for Bluetooth devices for %1 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>devices found:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Address</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nordic Thingy:52 (motion service)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nordic UART (text lines)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a raw log or walk CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>real time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>4 × faster</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recordings (*.log *.csv *.txt);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Noise (σ)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A still sensor in the demo house&apos;s field.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Bluetooth scan finished: %n device(s).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Scanning for Bluetooth devices…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>  %1 dBm</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::SensorDiagnosticsPanel</name>
    <message>
        <source>Static test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interference test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Static test done: %1 samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>what is tested, e.g. ᳞sk, no hand contact”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%v / %m samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold the sensor still, away from metal and electronics, during the test.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use as reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compare the next run with this one (Table V: reference ÷ run × 100 %).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load reference…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save result…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This run is now the reference; run the test again to compare.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load a static test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the static test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An event ends when the deviation falls below threshold − hysteresis.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vector |B − B₀|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>total intensity |F − F₀|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Baseline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hysteresis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Deviation of</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Take baseline and watch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save report…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> cm/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Table VI: the object&apos;s approach speed, for the range at which it started to interfere.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When the object reached the sensor, in seconds after the baseline.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Approach</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>contact at</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the interference report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Static test running: keep the sensor still.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save the static test: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved the static test to %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot load the static test: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference loaded: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Taking the baseline: keep objects away from the sensor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restart</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference: %1 (%2 samples). Δ columns as the paper&apos;s Table V: reference ÷ this run × 100 %.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No reference: use a run or load a saved one to compare two runs or two sensors.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Take a baseline with the sensor still, then bring the object closer.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Baseline %1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep objects away from the sensor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped (clear)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped (interference)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Deviation %1 %2 (max %3 %2); baseline F %4 ± %5 %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>range ≈ %1 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>range: needs an event, a speed and a contact time</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::SensorLiveView</name>
    <message>
        <source>%1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>X′, Y′, Z′ (sensor frame)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>field (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F, total intensity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Y′ against X′</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>X′ (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Y′ (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turn the sensor flat on the table: without a hard-iron offset the points lie on a circle around the origin.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::SensorPage</name>
    <message>
        <source>Sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Diagnostics (paper, Sec. II-A)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Streaming from %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No sensor connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Streaming</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opening</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::SlamMapView</name>
    <message>
        <source>%1 — ATE %2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Odometry only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RatSLAM experience map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>odometry only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RatSLAM path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>link</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>experience</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>current experience</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ground truth (rigidly aligned)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y (m)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::SlamMatchChart</name>
    <message>
        <source>matched or new</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>false match (&gt; 1 m apart)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>false match (&gt; 1 m apart): %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>false matches: no ground truth</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::SlamPage</name>
    <message>
        <source>Input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What RatSLAM runs on: the simulated robot in the demo house, a walk of the current site, or a walk CSV file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Odometry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>wheel v, w columns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pedestrian dead reckoning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ground truth + noise (simulated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Odometry of a replayed walk: its v, w columns, steps detected on its accelerometer, or simulated from its ground truth with the Kok-Solin noise and bias model (labelled as simulated in every export).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run one step (one sample) of RatSLAM.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back to step 0 with the parameters shown.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>real time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>5×</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>20×</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export run…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the experience map (JSON, CSV), trajectories, template and experience ids over time, the parameters and the summary into a folder.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Changed parameters apply at Reset.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>View templates over time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>template id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Experiences over time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>experience id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>State</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pose cell activity summed over heading (x right, y up; wraps on both axes).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pose cells (x-y, summed over θ)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters not accepted: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Demo robot: 4 laps of the house</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Demo robot, paper %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Walk: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Walk CSV file…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live sensor (unavailable)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open walk CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Walk CSV (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>4 laps through the house</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Demo robot: %1 at 0.5 m/s, 5 Hz; wheel odometry with noise and a gyro that over-reads turns by 5 %. Ground truth known.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 samples, odometry %3%4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Walk CSV: %1 (choose again to open another)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported the run (map, trajectories, matches, parameters, summary) to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export RatSLAM run to folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restart</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step %1 of %2
templates %3
experiences %4
links %5
loop closures %6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>
false matches %1 %
ATE odometry %2 m
ATE RatSLAM %3 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>
no ground truth:
no trajectory error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>
%1 steps moved &gt; 1 cell</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::SlamParamsPanel</name>
    <message>
        <source>&lt;b&gt;Table XII&lt;/b&gt; (paper defaults)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Match threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Local view: a new view template is made when the best match weight (product of Gaussian kernels over the field components) is below this. Paper: 0.5.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recency (samples)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Templates created within this many samples are not match candidates, so the reading just taken does not match itself (40 samples = 8 s at 5 Hz). Paper: 40.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pose cells x-y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of pose cells along x and along y; the network wraps, so the space covered is this times the cell size. Paper: 37.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Injection energy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Energy a matched view template injects at the pose cells it was remembered with; larger values snap the packet faster but also to false matches. Paper: 0.03.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Local view&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kernel sigma (µT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Standard deviation of the Gaussian kernel comparing a reading with a template, per component. Paper: 0.67 µT.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>X&apos;, Y&apos;, Z&apos; (paper)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>H, Z (heading-invariant)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F, H, Z (heading-invariant)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What a template holds: the sensor-frame components of the paper&apos;s eq. (7), or the tilt-compensated horizontal and vertical intensities, which do not change with the device&apos;s heading (hand-held devices).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Components</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sequence length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Readings per template, resampled by distance travelled (1 = a single reading, the paper). Longer sequences are more distinctive.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Pose cells and experience map&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell size (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Metres per pose cell in x and y; one step should move the packet at most one cell.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pose cells θ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of heading cells (36 = 10° each, RatSLAM default).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Experience threshold (cells)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A new experience when the pose-cell estimate moves further than this from the current experience (x, y and θ cells combined). RatSLAM default: 2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map correction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Share of each link&apos;s error corrected per relaxation pass of the experience map. RatSLAM default: 0.5.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Relaxation passes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Relaxation passes over all links after every change of the map. RatSLAM default: 10.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::StatisticsPage</name>
    <message>
        <source>Field variation and coverage per site (paper, Tables VII–VIII)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>σ is the standard deviation of a component over all fingerprints of the site: the larger it is, the more the field changes from cell to cell and the easier cells are to tell apart. The paper measured σ X′/Y′/Z′ of 5.70/4.63/5.11 µT in a house, 5.49/5.52/4.65 in an apartment and 6.99/4.84/8.08 in a lab (Table VII), against 1.45/1.28/0.55 in a garden and 3.53/3.30/2.65 in a street (Table VIII).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::app::SurveyPage</name>
    <message>
        <source>%v / %m samples, %1 s left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%v / %m samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the simulated sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A sensor without hardware in the demo building&apos;s field; it moves to each cell you capture.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Survey progress</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re-capture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undone: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redone: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A capture is running: wait for it or cancel it first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No sensor. Connect one on the Sensor page, or use the simulated sensor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No captures yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not yet on disk: the first capture creates an autosave file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every cell is saved as it completes, to the autosave file %1. Use File → Save As to name it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every cell is saved to %1 as it completes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples averaged per cell (the paper uses 200).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per cell:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> µT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A capture whose standard deviation exceeds this on any component is flagged as unstable.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stability limit (sd):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold the sensor still</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel capture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click an empty cell on the plan to capture it; click a captured one to select it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Selected cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note for this cell (e.g. “next to the radiator”)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No cell selected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell at (%1, %2) m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>
F %1 µT (sd %2)
X&apos; %3, Y&apos; %4, Z&apos; %5 µT
%6 samples, largest sd %7 µT%8
%9, %10</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> — unstable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>
Capturing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>
Not captured yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Walk mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start walk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finish</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bin walks into cells</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Average the walks&apos; samples per grid cell into fingerprints for the cells not captured yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording: %1 samples, %2 waypoints. Click the plan where you are as you pass landmarks.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n walk(s) stored for this site.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>lodestone::models</name>
    <message>
        <source>the device is held at the survey&apos;s orientation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Orientation fixed: %1, so the sensor axes point as they did during the survey.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Waiting for the first sample to show whether the sensor reports gravity.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor reports gravity, so the tilt-compensated horizontal and vertical components do not depend on how it is held.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor reports gravity, but the database was surveyed without it (it has no tilt-compensated H, Z), so only the total intensity is comparable.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor reports no gravity, and only the total intensity does not depend on the device&apos;s orientation.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>total intensity |B|, independent of how the device is held</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sensor x axis (depends on heading)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sensor y axis (depends on heading)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sensor z axis (vertical when the device is held level)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sensor-frame horizontal sqrt(X&apos;² + Y&apos;²), heading-invariant when level</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tilt-compensated vertical component (needs gravity)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tilt-compensated horizontal component (needs gravity)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The walk &apos;%1&apos; has fewer than two samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Odometry from ground truth needs a position for every sample; &apos;%1&apos; has none or a gap.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wheel odometry reads the v and w columns of a walk CSV; open the walk from its CSV file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No odometry for &apos;%1&apos;: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot read the walk %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::CalibrationStore</name>
    <message>
        <source>The calibration could not be stored in the project.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::CalibrationUploader</name>
    <message>
        <source>This sensor does not report its calibration back (it is no MotionCal-firmware device), so a calibration sent to it could not be confirmed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The calibration cannot be sent: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The calibration could not be written to %1 (is it connected?).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sent %1 bytes; waiting for the device to echo its new calibration…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sending cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The device confirmed the calibration (its Cal1 and Cal2 echo match what was sent).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>offsets (Cal1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> and </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>soft-iron matrix (Cal2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The device echoed a different calibration: its %1 do not match what was sent. The device may not have stored it; send again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No calibration echo from the device within %1 s; it may not have stored the calibration.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::CalibrationWizard</name>
    <message>
        <source>The sensor changed, so the calibration was restarted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live check</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Review</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Waiting for samples from the sensor…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Uncalibrated |B| = %1 µT, within the Earth&apos;s field range (%2–%3 µT).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Uncalibrated |B| = %1 µT is outside the Earth&apos;s field range (%2–%3 µT): check the sensor&apos;s unit and scale, and keep it away from magnets, steel and electronics.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect a sensor on the Sensor page first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No calibration can be made from these samples yet: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the metrics have not yet been good together</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This calibration is not acceptable yet: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no calibration to save.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only an acceptable calibration can be sent to the device.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Press Start to read the sensor&apos;s field.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect a sensor on the Sensor page, then press Start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold the sensor still while its field is read.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The field reads well. Press Rotate and turn the sensor slowly through every orientation.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enough samples: press Review.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coverage and fit are good: press Review.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Too fast: hold still a moment, then turn the sensor slowly and smoothly.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotate the sensor: tumble it slowly through every orientation (or one full turn flat on a table).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep rotating: %1 of %2 regions still empty.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep rotating: %1 samples so far.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Check the circles, then Save.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not acceptable yet: go back and rotate more.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved. Later samples of this sensor are corrected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gaps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Variance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wobble</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit error</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::CaptureSession</name>
    <message>
        <source>The sensor stopped sending samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor was replaced.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A capture is already running.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No sensor is streaming: connect one on the Sensor page.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A capture needs at least one sample.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor reported an error.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor disconnected.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::DiagnosticsInterferenceModel</name>
    <message>
        <source>The sensor was changed; the interference test stopped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ongoing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak deviation (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>㥏 at peak (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Invalid interference test settings: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect a sensor first: the interference test reads the streaming sensor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no interference test to save yet.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::DiagnosticsStaticTestModel</name>
    <message>
        <source>The sensor was changed during the static test; the test was stopped after %1 samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor failed during the static test; the test was stopped after %1 samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 standard errors: above about 3 the shift is more than sensor noise.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>As the paper&apos;s Table V: reference ÷ this run × 100 %; 100 % means equal.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Component</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>μ (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>σ (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ref. μ (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ref. σ (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Δμ (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Δσ (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shift (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A static test needs at least 2 samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect a sensor first: the static test reads the streaming sensor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Static test cancelled after %1 samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>previous run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no static test result to save yet.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::EvaluationModel</name>
    <message>
        <source>With the room known every estimate is restricted to the true room.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n test position(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n component(s) in the measurement model</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Mean [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Median [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>90th percentile [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Min [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Within 1 m [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Room correct [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No site is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::FieldStatisticsModel</name>
    <message>
        <source>sample standard deviation over the fingerprints (Tables VII-VIII)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fingerprints with a value of this component</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Std [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Min [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>n</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::FingerprintTableModel</name>
    <message numerus="yes">
        <source>%n sample(s) from %1</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>standard deviation of F over the samples of the cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>number of samples averaged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Room</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>n</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>X&apos; [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Y&apos; [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Z&apos; [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>H&apos; [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>㰿 [%1]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::HeatmapModel</name>
    <message>
        <source>Δ%1 [%2]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 [%2]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No site is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No fingerprint of this site has %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No grid cell was measured in both surveys.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::LiveLocalizationModel</name>
    <message>
        <source>Off the map: for %1 s or longer, even the best-matching fingerprint differs from the reading by more than %2 σ in at least one of the compared components. A correct map explains a reading within 4 σ with probability 99.99 %; beyond it the device is outside the surveyed area, the sensor is not calibrated, or the room changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Chosen by hand; automatic would compare %1. %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The site has no fingerprints to localize against.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sample not localized: %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::PlanEditor</name>
    <message>
        <source>Floor plans (*.png *.jpg *.jpeg *.pdf);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Floor plans (*.png *.jpg *.jpeg);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No site is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The change could not be recorded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not a readable PDF file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1 has %n page(s); page %2 does not exist.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>%1: page %2 could not be rendered.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This build of Lodestone cannot read PDF files (it was built without Qt PDF, Debian package qt6-pdf-dev). Export the page as PNG and import that.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot be read (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not a PNG or JPEG image Lodestone can read.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import floor plan %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set plan scale to %1 m/px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The new scale could not be recorded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The origin must be a point on the plan.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the site origin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The new origin could not be recorded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The grid cell must be between 0.1 m and 10 m.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set grid to %1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Room %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is already a room called %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A room needs at least three corners around a real area.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add room %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An obstacle needs an area (drag two opposite corners).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark obstacle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove room %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove obstacle</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::ProjectModel</name>
    <message>
        <source>%1: could not be read (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: could not be written (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot create the autosave folder %1: nothing was recorded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write the project file (%1): nothing was recorded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The change was not recorded: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The fingerprint to delete is no longer in the project.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The fingerprint to change is no longer in the project.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The walk to delete is no longer in the project.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The calibration was not recorded: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::ReportModel</name>
    <message>
        <source>No report: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, route %2 (Table XI)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, room known (Table X)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, room unknown (Table IX)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, room known</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Build the report first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::RouteModel</name>
    <message>
        <source>The site has no fingerprints to estimate a route against.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The site has no recorded walk. Record or import a route with ground truth first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No route point could be estimated: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N/A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>room known
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>global
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>median [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>90th percentile [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>min [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>max [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt; 1 m [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>room [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>route points</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::SensorStatisticsModel</name>
    <message>
        <source>Quantity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>State</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rate (Hz)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last sample (s ago)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gaps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dropped (estimated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bytes received</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reconnects</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parse errors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>  %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start-up lines skipped</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::SiteStatisticsModel</name>
    <message>
        <source>σ %1 [%2]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Standard deviation of %1 over the site&apos;s fingerprints (paper, Tables VII–VIII)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grid cells holding at least one fingerprint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Surveyed cells times the cell area</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sum of the room outlines drawn on the plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fingerprints</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Surveyed cells</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell size [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Surveyed area [m²]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Room area [m²]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::SlamModel</name>
    <message>
        <source>The connected source (%1) delivers magnetometer and IMU samples without odometry.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No live source is connected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RatSLAM needs odometry with every reading, and pedestrian dead reckoning needs the whole walk (to pick the heading axis), so live SLAM is not available yet: record the walk, then replay it here with PDR or wheel odometry.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The input has odometry or readings for only part of its %1 steps.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RatSLAM stopped at step %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to export: the run has not started.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export to %1 failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::SourceManager</name>
    <message>
        <source>The stored calibration of %1 cannot be used: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::SurveyModel</name>
    <message>
        <source>(%1, %2) m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>empty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>capturing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>warned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is outside the survey area (no room there, or an obstacle).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capturing %1: hold the sensor still.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture cancelled; nothing was stored.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The capture at %1 could not be stored.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Captured %1: F = %2 µT, largest sd %3 µT.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unstable capture at %1: the sd of %2 is %3 µT (limit %4 µT). The sensor moved or something interfered; re-capture the cell.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture at %1 abandoned: %2 Nothing was stored; it restarts when the sensor streams again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor is back: resuming the capture at %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 cells (%3 %)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>, %n unstable</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Survey complete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (capture time only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time left: unknown until two cells are captured</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>About %n s left</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>About %n min left</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>About %1 h %2 min left</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::models::SurveyWalkModel</name>
    <message>
        <source>The sensor stopped during the walk: finish it to keep what was recorded, or cancel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Walk cancelled: another site was chosen.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A walk is already being recorded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no site to walk in.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No sensor is streaming: connect one on the Sensor page.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Walk %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording a walk: click the plan where you are each time you pass a landmark.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No sample yet: wait for the sensor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No walk is being recorded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The walk needs at least two waypoints to place its samples; it was not stored.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Walk stored: %n samples.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>This site has no walks to bin.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Bin %n walk(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Binned %n walk(s): </source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n new fingerprint(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n cell(s) already captured kept</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>lodestone::report</name>
    <message>
        <source>Error [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Test positions [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Properties</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sigma %1 µT, protocol %2, estimate %3, database %4 (%5 fingerprints)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, room known</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance along the route [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 [µT]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fingerprint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, %2: room unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: room known</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lodestone evaluation report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Project: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(unnamed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Algorithm 1 with the Gaussian kernel exp(-(z - z_db)^2 / (2 sigma^2)); sigma %1 µT; feasibility protocol %2 (%3); estimate %4; route points every %5.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>each test fingerprint left out of the database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>each test fingerprint kept in the database, as the paper</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sample</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Site %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 fingerprints in %2 rooms; H and Z are %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tilt-compensated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>in the sensor frame (H&apos;, Z&apos;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: F cell map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure %1. Heatmap of F [µT], database %2 (%3 fingerprints), slashed cells unsurveyed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No Table X for %1: %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Table X</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Table IX</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>room known</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>room unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1. %2, %3: components F | %4 | %5; %6.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CDF of the error, %1, %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure %1. Cumulative distribution of the error (%2, %3): green F, blue %4, red %5; %6.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>route %1, sigma %2 µT, estimate %3, points every %4, database %5 (%6 fingerprints)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>room known, %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>global, %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Global</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Room known</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Table XI. Route estimation, %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CDF of the route error, %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure %1. Cumulative distribution of the route error; solid global, dashed room known; %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure %1. True route (blue) and estimated route (green) over the F map, for the component set with the lowest global mean error (named above the maps); left room unknown, right room known; %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>correlation route vs fingerprint: X&apos; %1, Y&apos; %2, Z&apos; %3, F %4; mean of X&apos;, Y&apos;, Z&apos; %5 (the paper: 0.93); %6 route points within one grid cell of a fingerprint, %7 farther</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 along %2 and at the same fingerprints</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure %1. %2 along the route and the fingerprint at the same positions; %3; %4.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>writing %1 failed</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::sensors</name>
    <message>
        <source>Unknown option &apos;%1&apos; for a %2: source (known: %3).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; must be a number from %3 to %4.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; needs three value indices, like %1=0,1,2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; is not a UUID.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; applies only with protocol=shimmer3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;calibration=%1&apos;: use device or datasheet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>protocol=%1 is a BLE profile; use a ble: source.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>profile=gatt needs the notify characteristic: char=UUID.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;type=%1&apos;: use float32, int16, uint16 or int32.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;unit=%1&apos; is not a magnetometer unit (ut, nt, gauss, mg, counts).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;accel_unit=%1&apos;: use g or ms2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The Nordic UART Service carries text lines: use a line protocol (motioncal, vectornav, xyz, numeric) or auto.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown BLE profile &apos;%1&apos; (thingy52, nus, sciencejournal, gatt).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;random=%1&apos;: use 1 or 0.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a Bluetooth address (expected AA:BB:CC:DD:EE:FF).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a Bluetooth source.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protocol options rejected: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; is not a number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; needs three column numbers from 0 to %3, like %1=0,1,2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown protocol &apos;%1&apos; (motioncal, vectornav, xyz, numeric, shimmer3, or auto).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; applies only with protocol=%2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;counts_per_ut&apos; must be positive.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;sep=%1&apos;: use auto, comma, semicolon, tab or space.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;lines=%1&apos;: use raw, uni or auto.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;checksum=%1&apos;: use required or optional.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a source URI: it needs a scheme (serial:, bt:, ble:, replay:, sim:).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Option &apos;%1&apos; needs the form key=value.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Option &apos;%1&apos; is given twice.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A serial: source needs a device path, like serial:/dev/ttyUSB0.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;baud=%1&apos; is not a baud rate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A bt: source needs a device address, like bt:00:11:22:33:44:55.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A ble: source needs a device address, like ble:C0:11:22:33:44:55.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A replay: source needs a file, like replay:walk.csv.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;speed&apos; must be 0 (as fast as possible) or positive.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The simulator knows one site: use sim:demo.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;rate&apos; must be in (0, 1000] Hz.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;noise&apos; must not be negative.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;seed&apos; must be a whole number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;offset&apos; needs three values in uT, like offset=10,-5,3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown source scheme &apos;%1:&apos; (serial:, bt:, ble:, replay:, sim:).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::BleSource</name>
    <message>
        <source>No BLE connection to %1 within %2 s. Is it switched on and in range?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>BLE device %1 is not known to this computer. Scan for it first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No usable Bluetooth adapter (is Bluetooth on?).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not connect to %1 (out of range, switched off, connected to another host, or Bluetooth is off).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 closed the connection.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 refused access (pairing needed?).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lodestone is not allowed to use Bluetooth.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The BLE connection to %1 failed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(Detail: %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a Bluetooth address (expected AA:BB:CC:DD:EE:FF).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 has no service %2. Is it the right device and profile?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No service of %1 has the characteristic %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The service %1 of %2 has no characteristic %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The characteristic %1 of %2 cannot notify.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 has no writable motion configuration; its raw-data rate is left as it is.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enabling notifications on %1 reported an error; waiting for data anyway.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Writing to %1 failed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Service discovery on %1 failed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 disconnected during service discovery.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lost the BLE connection to %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Gave up after %n reconnection attempt(s).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Reconnecting in %1 s (attempt %2).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::BluetoothClassicSource</name>
    <message>
        <source>Bluetooth device %1 is not known to this computer. Pair it first (`bluetoothctl pair %1`) or scan for it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 offers no serial port (SPP) service.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 closed the connection.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The Bluetooth link to %1 failed (out of range or switched off?).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lodestone is not allowed to use Bluetooth.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This system does not support RFCOMM connections.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not connect to %1 over Bluetooth.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(Detail: %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stop streaming</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>inquiry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>set sensors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>set sampling rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calibration read-out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>start streaming</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a Bluetooth address (expected AA:BB:CC:DD:EE:FF).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 did not answer the Shimmer3 &quot;%2&quot; command within %3 s. Is it a Shimmer3 with BtStream firmware (protocol=shimmer3)?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No connection to %1 within %2 s. Is it switched on, in range and paired?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lost the Bluetooth connection to %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Gave up after %n reconnection attempt(s).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Reconnecting in %1 s (attempt %2).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::BluetoothScanner</name>
    <message>
        <source>Bluetooth is off. Turn it on (system settings, or `bluetoothctl power on`) and scan again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No Bluetooth adapter found. Plug one in, or check that it is not blocked (`rfkill list`).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot talk to the Bluetooth service. Check that bluetoothd is running (`systemctl status bluetooth`).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lodestone is not allowed to use Bluetooth. Grant the Bluetooth permission and scan again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bluetooth scanning needs the location service, which is off.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bluetooth discovery is not supported on this system.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bluetooth discovery failed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(Detail: %1)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::ParsedStreamSource</name>
    <message>
        <source>No known sensor protocol in the first %1 bytes (%2). Check the baud rate, or choose the protocol by hand.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::RawLogRecorder</name>
    <message>
        <source>There is no source to record.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write %1: the folder %2 does not exist or is not writable.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording stopped: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::ReplaySource</name>
    <message numerus="yes">
        <source>%n bad line(s) skipped; the first, line %1: %2</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>the unfinished last line was dropped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 holds no samples to replay.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The walk &quot;%1&quot; has no samples to replay.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::SampleSource</name>
    <message>
        <source>Disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connecting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Streaming</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::SerialSource</name>
    <message>
        <source> (SN %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 does not accept %2 baud: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot set %1 baud 8N1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the device stopped answering reads</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 disconnected: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 disconnected (%2); reconnecting.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::SimulatedSource</name>
    <message>
        <source>The simulated sensor needs a positive sample rate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A simulated path needs at least one point and a positive speed.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Geomagnetic indoor surveying and localization</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interface language: en, nl, fr or de (default: the system&apos;s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Project file to open (default: the demo site)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Showing the built-in demo site instead.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
