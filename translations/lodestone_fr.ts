<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
<context>
    <name>DatabaseExport</name>
    <message>
        <source>CSV (*.csv);;JSON (*.json);;GeoJSON (*.geojson);;GeoPackage (*.gpkg)</source>
        <translation>CSV (*.csv);;JSON (*.json);;GeoJSON (*.geojson);;GeoPackage (*.gpkg)</translation>
    </message>
    <message>
        <source>fingerprints</source>
        <translation>empreintes</translation>
    </message>
    <message>
        <source>No site is open.</source>
        <translation>Aucun site n&apos;est ouvert.</translation>
    </message>
    <message>
        <source>%1: choose a file ending in .csv, .json, .geojson or .gpkg.</source>
        <translation>%1&#xa0;: choisissez un fichier se terminant par .csv, .json, .geojson ou .gpkg.</translation>
    </message>
    <message>
        <source>%1 has no geo-reference, and GeoJSON coordinates are longitude and latitude. Set one on the Floor plan page (Geo-reference…), or export as GeoPackage, which keeps the site&apos;s metres.</source>
        <translation>%1 n&apos;a pas de géoréférence, et les coordonnées GeoJSON sont des longitudes et latitudes. Définissez-en une sur la page Plan d&apos;étage (Géoréférence…), ou exportez en GeoPackage, qui garde les mètres du site.</translation>
    </message>
    <message>
        <source>Exported 1 fingerprint of %1 to %2.</source>
        <translation>1 empreinte de %1 exportée vers %2.</translation>
    </message>
    <message>
        <source>Exported %1 fingerprints of %2 to %3.</source>
        <translation>%1 empreintes de %2 exportées vers %3.</translation>
    </message>
</context>
<context>
    <name>HeatmapExport</name>
    <message>
        <source>%1 could not be written (check the folder exists and is writable).</source>
        <translation>Impossible d&apos;écrire %1 (vérifiez que le dossier existe et est accessible en écriture).</translation>
    </message>
</context>
<context>
    <name>PlanAxesItem</name>
    <message>
        <source>Site origin (x = 0, y = 0) and axes</source>
        <translation>Origine du site (x = 0, y = 0) et axes</translation>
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
        <translation>Projets Lodestone (*.lodestone);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Auto (detect from the first lines)</source>
        <translation>Auto (détection sur les premières lignes)</translation>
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
        <translation>Lignes étiquetées X: Y: Z:</translation>
    </message>
    <message>
        <source>Numeric columns (uT)</source>
        <translation>Colonnes numériques (uT)</translation>
    </message>
    <message>
        <source>Static test (*.json);;All files (*)</source>
        <translation>Test statique (*.json);;Tous les fichiers (*)</translation>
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
        <translation>Réacquisition de %1</translation>
    </message>
    <message>
        <source>Capture %1</source>
        <translation>Acquisition de %1</translation>
    </message>
    <message>
        <source>Delete %1</source>
        <translation>Suppression de %1</translation>
    </message>
    <message>
        <source>Delete fingerprint</source>
        <translation>Suppression de l&apos;empreinte</translation>
    </message>
    <message>
        <source>Edit note</source>
        <translation>Modification de la note</translation>
    </message>
    <message>
        <source>Record walk %1</source>
        <translation>Enregistrement du parcours %1</translation>
    </message>
</context>
<context>
    <name>lodestone::app::CalibrationCoverageView</name>
    <message>
        <source>Coverage: %1 of %2 sphere regions filled</source>
        <translation>Couverture&#xa0;: %1 régions de la sphère remplies sur %2</translation>
    </message>
    <message>
        <source>Coverage: %1 of %2 circle sectors filled</source>
        <translation>Couverture&#xa0;: %1 secteurs du cercle remplis sur %2</translation>
    </message>
    <message>
        <source>longitude 0°</source>
        <translation>longitude 0°</translation>
    </message>
    <message>
        <source>360°</source>
        <translation>360°</translation>
    </message>
    <message>
        <source>top row: field along +z&apos;, bottom: −z&apos;</source>
        <translation>rangée du haut&#xa0;: champ selon +z&apos;, du bas&#xa0;: −z&apos;</translation>
    </message>
</context>
<context>
    <name>lodestone::app::CalibrationLightsView</name>
    <message>
        <source>(good &lt; %1 %)</source>
        <translation>(bon &lt; %1 %)</translation>
    </message>
    <message>
        <source>Acceptable: all four metrics good</source>
        <translation>Acceptable&#xa0;: les quatre indicateurs sont bons</translation>
    </message>
    <message>
        <source>Not acceptable yet</source>
        <translation>Pas encore acceptable</translation>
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
        <translation>Qualité</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Résultat</translation>
    </message>
    <message>
        <source>Use the soft-iron matrix for compass headings only</source>
        <translation>Utiliser la matrice de fer doux pour les caps de boussole uniquement</translation>
    </message>
    <message>
        <source>Survey and localization data always get the hard-iron correction only: the building&apos;s soft-iron distortions are what localization measures.</source>
        <translation>Les données de relevé et de localisation ne reçoivent toujours que la correction de fer dur&#xa0;: les distorsions de fer doux du bâtiment sont précisément ce que mesure la localisation.</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Démarrer</translation>
    </message>
    <message>
        <source>Rotate</source>
        <translation>Rotation</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Vérification</translation>
    </message>
    <message>
        <source>Back to rotating</source>
        <translation>Retour à la rotation</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Enregistrer</translation>
    </message>
    <message>
        <source>Send calibration</source>
        <translation>Envoyer l&apos;étalonnage</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Sensor: %1 (%2)%3</source>
        <translation>Capteur&#xa0;: %1 (%2)%3</translation>
    </message>
    <message>
        <source>, calibrated</source>
        <translation>, étalonné</translation>
    </message>
    <message>
        <source>, not calibrated</source>
        <translation>, non étalonné</translation>
    </message>
    <message>
        <source>No sensor connected.</source>
        <translation>Aucun capteur connecté.</translation>
    </message>
    <message>
        <source>Store this calibration in the device (MotionCal firmware)</source>
        <translation>Enregistrer cet étalonnage dans l&apos;appareil (micrologiciel MotionCal)</translation>
    </message>
    <message>
        <source>Only MotionCal-firmware devices can store a calibration</source>
        <translation>Seuls les appareils à micrologiciel MotionCal peuvent enregistrer un étalonnage</translation>
    </message>
    <message>
        <source>No fit yet: %1</source>
        <translation>Pas encore d&apos;ajustement&#xa0;: %1</translation>
    </message>
    <message>
        <source>The fit appears here after rotating.</source>
        <translation>L&apos;ajustement apparaît ici après la rotation.</translation>
    </message>
    <message>
        <source>unknown (rotation axis)</source>
        <translation>inconnu (axe de rotation)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Model:&lt;/b&gt; %1 (%2 samples)&lt;br&gt;&lt;i&gt;%3&lt;/i&gt;&lt;br&gt;</source>
        <translation>&lt;b&gt;Modèle&#xa0;:&lt;/b&gt; %1 (%2 échantillons)&lt;br&gt;&lt;i&gt;%3&lt;/i&gt;&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Offset (µT):&lt;/b&gt; x&apos; %1, y&apos; %2, z&apos; %3&lt;br&gt;</source>
        <translation>&lt;b&gt;Décalage (µT)&#xa0;:&lt;/b&gt; x&apos; %1, y&apos; %2, z&apos; %3&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Field:&lt;/b&gt; %1 µT&lt;br&gt;</source>
        <translation>&lt;b&gt;Champ&#xa0;:&lt;/b&gt; %1 µT&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Soft-iron matrix:&lt;/b&gt;&lt;br&gt;&lt;tt&gt;</source>
        <translation>&lt;b&gt;Matrice de fer doux&#xa0;:&lt;/b&gt;&lt;br&gt;&lt;tt&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Residuals:&lt;/b&gt; RMS %1 µT (fit error %2 %)</source>
        <translation>&lt;b&gt;Résidus&#xa0;:&lt;/b&gt; RMS %1 µT (erreur d&apos;ajustement %2 %)</translation>
    </message>
    <message>
        <source>, max %1 µT</source>
        <translation>, max %1 µT</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;b&gt;Not acceptable:&lt;/b&gt; %1</source>
        <translation>&lt;br&gt;&lt;b&gt;Non acceptable&#xa0;:&lt;/b&gt; %1</translation>
    </message>
    <message>
        <source>; </source>
        <translation>&#xa0;; </translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;b&gt;Saved&lt;/b&gt; to the project and this sensor&apos;s settings.</source>
        <translation>&lt;br&gt;&lt;b&gt;Enregistré&lt;/b&gt; dans le projet et les paramètres de ce capteur.</translation>
    </message>
</context>
<context>
    <name>lodestone::app::CalibrationProjectionView</name>
    <message>
        <source>%1 – %2 plane</source>
        <translation>Plan %1 – %2</translation>
    </message>
    <message>
        <source>%1 (µT)</source>
        <translation>%1 (µT)</translation>
    </message>
    <message>
        <source>after calibration</source>
        <translation>après étalonnage</translation>
    </message>
    <message>
        <source>before (raw)</source>
        <translation>avant (brut)</translation>
    </message>
    <message>
        <source>raw samples</source>
        <translation>échantillons bruts</translation>
    </message>
</context>
<context>
    <name>lodestone::app::ErrorCdfChart</name>
    <message>
        <source>Cumulative distribution of the localization error</source>
        <translation>Distribution cumulée de l&apos;erreur de localisation</translation>
    </message>
    <message>
        <source>Error [m]</source>
        <translation>Erreur [m]</translation>
    </message>
    <message>
        <source>Test positions [%]</source>
        <translation>Positions de test [%]</translation>
    </message>
</context>
<context>
    <name>lodestone::app::EvaluationPage</name>
    <message>
        <source>Localization accuracy (paper, Tables IX–X)</source>
        <translation>Précision de localisation (article, tableaux IX–X)</translation>
    </message>
    <message>
        <source>Field variation over the site (Tables VII–VIII)</source>
        <translation>Variation du champ sur le site (tableaux VII–VIII)</translation>
    </message>
    <message>
        <source>Leave one out</source>
        <translation>Exclure le point testé</translation>
    </message>
    <message>
        <source>Include self (paper)</source>
        <translation>Inclure le point testé (article)</translation>
    </message>
    <message>
        <source>Leave one out: each test fingerprint is removed from the database it is located against.
Include self: it stays in, as in the paper&apos;s feasibility tests.</source>
        <translation>Exclure le point testé&#xa0;: chaque empreinte de test est retirée de la base de données par rapport à laquelle elle est localisée.
Inclure le point testé&#xa0;: elle y reste, comme dans les tests de faisabilité de l&apos;article.</translation>
    </message>
    <message>
        <source>Room known</source>
        <translation>Pièce connue</translation>
    </message>
    <message>
        <source>Compare only with fingerprints in the test position&apos;s room (Table X)</source>
        <translation>Comparer uniquement aux empreintes de la pièce de la position de test (tableau X)</translation>
    </message>
    <message>
        <source>Standard deviation of the measurement model&apos;s Gaussian kernel (paper, Sec. III-A: 2 µT)</source>
        <translation>Écart type du noyau gaussien du modèle de mesure (article, sect. III-A&#xa0;: 2 µT)</translation>
    </message>
    <message>
        <source>Protocol:</source>
        <translation>Protocole&#xa0;:</translation>
    </message>
    <message>
        <source>σ:</source>
        <translation>σ&#xa0;:</translation>
    </message>
    <message>
        <source>%1 test positions; estimate: weighted mean of all fingerprint positions (paper, equation 8).</source>
        <translation>%1 positions de test&#xa0;; estimation&#xa0;: moyenne pondérée de toutes les positions d&apos;empreintes (article, équation 8).</translation>
    </message>
</context>
<context>
    <name>lodestone::app::FloorPlanPage</name>
    <message>
        <source>Move the mouse over the plan to read the field; drag to pan, wheel to zoom.</source>
        <translation>Survolez le plan avec la souris pour lire le champ&#xa0;; faites glisser pour déplacer, molette pour zoomer.</translation>
    </message>
    <message>
        <source>Cells</source>
        <translation>Cellules</translation>
    </message>
    <message>
        <source>Interpolated (IDW)</source>
        <translation>Interpolé (IDW)</translation>
    </message>
    <message>
        <source>Auto range</source>
        <translation>Plage auto</translation>
    </message>
    <message>
        <source>Off: a fixed colour scale, to compare sites or surveys</source>
        <translation>Désactivé&#xa0;: une échelle de couleurs fixe, pour comparer des sites ou des relevés</translation>
    </message>
    <message>
        <source>Reverse colours</source>
        <translation>Inverser les couleurs</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Ajuster</translation>
    </message>
    <message>
        <source>Show the whole site (or double-click the plan)</source>
        <translation>Afficher tout le site (ou double-cliquer sur le plan)</translation>
    </message>
    <message>
        <source>Component:</source>
        <translation>Composante&#xa0;:</translation>
    </message>
    <message>
        <source>Map:</source>
        <translation>Carte&#xa0;:</translation>
    </message>
    <message>
        <source>%1 of %2 cells changed by more than %3 %4</source>
        <translation>%1 cellules sur %2 ont changé de plus de %3 %4</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Points</translation>
    </message>
    <message>
        <source>Mark where each fingerprint was measured</source>
        <translation>Marquer l&apos;endroit où chaque empreinte a été mesurée</translation>
    </message>
    <message>
        <source>Opacity of the field map over the plan</source>
        <translation>Opacité de la carte du champ sur le plan</translation>
    </message>
    <message>
        <source>Show this survey minus another survey of the same site, per grid cell (paper, Figures 9–10)</source>
        <translation>Afficher ce relevé moins un autre relevé du même site, par cellule de la grille (article, figures 9–10)</translation>
    </message>
    <message>
        <source>Cells whose change exceeds this are outlined in red</source>
        <translation>Les cellules dont la variation dépasse cette valeur sont entourées en rouge</translation>
    </message>
    <message>
        <source>Export PNG…</source>
        <translation>Exporter en PNG…</translation>
    </message>
    <message>
        <source>Save the plan, the map, the legend and the scale bar as one image</source>
        <translation>Enregistrer le plan, la carte, la légende et la barre d&apos;échelle dans une seule image</translation>
    </message>
    <message>
        <source>Export heatmap</source>
        <translation>Exporter la carte de chaleur</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>Images PNG (*.png)</translation>
    </message>
    <message>
        <source>Cannot export the heatmap</source>
        <translation>Impossible d&apos;exporter la carte de chaleur</translation>
    </message>
    <message>
        <source>Map opacity:</source>
        <translation>Opacité de la carte&#xa0;:</translation>
    </message>
    <message>
        <source>Compare with:</source>
        <translation>Comparer avec&#xa0;:</translation>
    </message>
    <message>
        <source>— (field map)</source>
        <translation>— (carte du champ)</translation>
    </message>
    <message>
        <source>Remove this obstacle</source>
        <translation>Supprimer cet obstacle</translation>
    </message>
    <message>
        <source>Remove room %1</source>
        <translation>Supprimer la pièce %1</translation>
    </message>
    <message>
        <source>%1 minus %2</source>
        <translation>%1 moins %2</translation>
    </message>
    <message>
        <source>difference per cell</source>
        <translation>différence par cellule</translation>
    </message>
    <message>
        <source>cell map</source>
        <translation>carte par cellules</translation>
    </message>
    <message>
        <source>interpolated (IDW)</source>
        <translation>interpolée (IDW)</translation>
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
        <translation>Processus gaussien</translation>
    </message>
    <message>
        <source>Gaussian process: uncertainty (sd)</source>
        <translation>Processus gaussien&#xa0;: incertitude (écart-type)</translation>
    </message>
    <message>
        <source>Cells: each fingerprint fills its grid cell (paper, Figure 7).
Interpolated: inverse-distance weighting, never extrapolated past 2 m.
Gaussian process: the field predicted between the fingerprints, with its
uncertainty: the sd view shows where the map is weak and needs more cells.</source>
        <translation>Cellules&#xa0;: chaque empreinte remplit sa cellule de grille (article, figure 7).
Interpolée&#xa0;: pondération par l&apos;inverse de la distance, jamais extrapolée au-delà de 2 m.
Processus gaussien&#xa0;: le champ prédit entre les empreintes, avec son
incertitude&#xa0;: la vue écart-type montre où la carte est faible et demande plus de cellules.</translation>
    </message>
    <message numerus="yes">
        <source>%n changed region(s) circled: fingerprints the other survey&apos;s map does not explain (|z| &gt; %1)</source>
        <translation>
            <numerusform>%n zone modifiée entourée&#xa0;: empreintes que la carte de l&apos;autre relevé n&apos;explique pas (|z| &gt; %1)</numerusform>
            <numerusform>%n zones modifiées entourées&#xa0;: empreintes que la carte de l&apos;autre relevé n&apos;explique pas (|z| &gt; %1)</numerusform>
        </translation>
    </message>
    <message>
        <source>difference of the Gaussian-process maps</source>
        <translation>différence des cartes par processus gaussien</translation>
    </message>
    <message>
        <source>Gaussian-process uncertainty</source>
        <translation>incertitude du processus gaussien</translation>
    </message>
    <message>
        <source>Gaussian-process map</source>
        <translation>carte par processus gaussien</translation>
    </message>
    <message>
        <source> — sd of %1 = %2 %3</source>
        <translation> — écart-type de %1 = %2 %3</translation>
    </message>
    <message>
        <source>No other site of this project surveys this floor (their rooms or surveyed cells overlap by less than half), so there is nothing to compare with.</source>
        <translation>Aucun autre site de ce projet ne relève cet étage (leurs pièces ou cellules relevées se recouvrent à moins de moitié)&#xa0;: il n&apos;y a rien à comparer.</translation>
    </message>
</context>
<context>
    <name>lodestone::app::FloorPlanTools</name>
    <message>
        <source>Import plan…</source>
        <translation>Importer un plan…</translation>
    </message>
    <message>
        <source>A PNG or JPEG image, or the first page of a PDF</source>
        <translation>Une image PNG ou JPEG, ou la première page d&apos;un PDF</translation>
    </message>
    <message>
        <source>A PNG or JPEG image (this build cannot read PDF: export the page as PNG)</source>
        <translation>Une image PNG ou JPEG (cette version ne peut pas lire les PDF&#xa0;: exportez la page en PNG)</translation>
    </message>
    <message>
        <source>Pan</source>
        <translation>Déplacer</translation>
    </message>
    <message>
        <source>Drag to pan, wheel to zoom, double-click to fit</source>
        <translation>Faites glisser pour déplacer, molette pour zoomer, double-clic pour ajuster</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Échelle</translation>
    </message>
    <message>
        <source>Click both ends of a long known distance, then type it</source>
        <translation>Cliquez sur les deux extrémités d&apos;une longue distance connue, puis saisissez-la</translation>
    </message>
    <message>
        <source>Origin</source>
        <translation>Origine</translation>
    </message>
    <message>
        <source>Click the point that becomes x = 0, y = 0 (x right, y up)</source>
        <translation>Cliquez sur le point qui devient x = 0, y = 0 (x vers la droite, y vers le haut)</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Pièce</translation>
    </message>
    <message>
        <source>Click the corners of a room; Finish (or click the first corner) closes it</source>
        <translation>Cliquez sur les coins d&apos;une pièce&#xa0;; Terminer (ou un clic sur le premier coin) la ferme</translation>
    </message>
    <message>
        <source>Obstacle</source>
        <translation>Obstacle</translation>
    </message>
    <message>
        <source>Click two opposite corners of a cabinet or wardrobe: its cells are not surveyed</source>
        <translation>Cliquez sur deux coins opposés d&apos;un meuble ou d&apos;une armoire&#xa0;: ses cellules ne sont pas relevées</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Undo %1</source>
        <translation>Annuler %1</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Rétablir</translation>
    </message>
    <message>
        <source>Redo %1</source>
        <translation>Rétablir %1</translation>
    </message>
    <message>
        <source>Grid:</source>
        <translation>Grille&#xa0;:</translation>
    </message>
    <message>
        <source>1 m (paper)</source>
        <translation>1 m (article)</translation>
    </message>
    <message>
        <source>0.5 m (bedroom)</source>
        <translation>0,5 m (chambre)</translation>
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
        <translation>Taille des cellules de la grille de relevé</translation>
    </message>
    <message>
        <source>Grid offset: where a cell corner lies, in site metres</source>
        <translation>Décalage de la grille&#xa0;: position d&apos;un coin de cellule, en mètres du site</translation>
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
        <translation>décalage</translation>
    </message>
    <message>
        <source>Plan:</source>
        <translation>Plan&#xa0;:</translation>
    </message>
    <message>
        <source>Opacity of the floor plan image</source>
        <translation>Opacité de l&apos;image du plan</translation>
    </message>
    <message>
        <source>Distance:</source>
        <translation>Distance&#xa0;:</translation>
    </message>
    <message>
        <source>Apply scale</source>
        <translation>Appliquer l&apos;échelle</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Nom&#xa0;:</translation>
    </message>
    <message>
        <source>Finish room</source>
        <translation>Terminer la pièce</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Drag to pan, wheel to zoom, double-click to fit.</source>
        <translation>Faites glisser pour déplacer, molette pour zoomer, double-clic pour ajuster.</translation>
    </message>
    <message>
        <source>Scale: click point %1 of 2 at the ends of a long wall or corridor.</source>
        <translation>Échelle&#xa0;: cliquez sur le point %1 sur 2 aux extrémités d&apos;un long mur ou couloir.</translation>
    </message>
    <message>
        <source>Scale: type the measured distance and apply.</source>
        <translation>Échelle&#xa0;: saisissez la distance mesurée et appliquez.</translation>
    </message>
    <message>
        <source>Origin: click the point that becomes x = 0, y = 0.</source>
        <translation>Origine&#xa0;: cliquez sur le point qui devient x = 0, y = 0.</translation>
    </message>
    <message numerus="yes">
        <source>Room: %n corner(s) placed; click the first corner or Finish to close.</source>
        <translation>
            <numerusform>Pièce&#xa0;: %n coin placé&#xa0;; cliquez sur le premier coin ou sur Terminer pour fermer.</numerusform>
            <numerusform>Pièce&#xa0;: %n coins placés&#xa0;; cliquez sur le premier coin ou sur Terminer pour fermer.</numerusform>
        </translation>
    </message>
    <message>
        <source>Obstacle: click one corner.</source>
        <translation>Obstacle&#xa0;: cliquez sur un coin.</translation>
    </message>
    <message>
        <source>Obstacle: click the opposite corner.</source>
        <translation>Obstacle&#xa0;: cliquez sur le coin opposé.</translation>
    </message>
    <message>
        <source>Click the two ends of the reference first.</source>
        <translation>Cliquez d&apos;abord sur les deux extrémités de la référence.</translation>
    </message>
    <message>
        <source>The two points are less than a pixel apart.</source>
        <translation>Les deux points sont à moins d&apos;un pixel l&apos;un de l&apos;autre.</translation>
    </message>
    <message>
        <source>%1 px → %2 m/px</source>
        <translation>%1 px → %2 m/px</translation>
    </message>
    <message>
        <source>under 5 m</source>
        <translation>moins de 5 m</translation>
    </message>
    <message>
        <source>%1 % of the plan width</source>
        <translation>%1 % de la largeur du plan</translation>
    </message>
    <message>
        <source> — short reference (%1): one pixel of click error is %2 % of the scale; use a long wall.</source>
        <translation> — référence courte (%1)&#xa0;: un pixel d&apos;erreur de clic représente %2 % de l&apos;échelle&#xa0;; utilisez un long mur.</translation>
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
        <translation>Échelle du plan&#xa0;: %1 m/px (%2 px/m)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Scale not set&lt;/b&gt;: use Scale before drawing</source>
        <translation>&lt;b&gt;Échelle non définie&lt;/b&gt;&#xa0;: utilisez Échelle avant de dessiner</translation>
    </message>
    <message>
        <source>No plan image</source>
        <translation>Aucune image de plan</translation>
    </message>
    <message>
        <source>Import floor plan</source>
        <translation>Importer un plan d&apos;étage</translation>
    </message>
    <message>
        <source>Floor %1</source>
        <translation>Étage %1</translation>
    </message>
    <message>
        <source>Add floor</source>
        <translation>Ajouter un étage</translation>
    </message>
    <message>
        <source>Name of the new floor:</source>
        <translation>Nom du nouvel étage&#xa0;:</translation>
    </message>
    <message>
        <source>Cannot add the floor</source>
        <translation>Impossible d&apos;ajouter l&apos;étage</translation>
    </message>
    <message>
        <source>Floor “%1” was added and is now the current site. Import its floor plan image now?</source>
        <translation>L&apos;étage «&#xa0;%1&#xa0;» a été ajouté et est maintenant le site courant. Importer maintenant l&apos;image de son plan&#xa0;?</translation>
    </message>
    <message>
        <source>Add floor…</source>
        <translation>Ajouter un étage…</translation>
    </message>
    <message>
        <source>Add another floor (site) to the project, with its own plan and survey</source>
        <translation>Ajouter un autre étage (site) au projet, avec son propre plan et son propre relevé</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>Axe</translation>
    </message>
    <message>
        <source>After the origin: click a point along the site&apos;s +x axis (a long wall); the axes turn, nothing moves on the plan</source>
        <translation>Après l&apos;origine&#xa0;: cliquez sur un point le long de l&apos;axe +x du site (un long mur)&#xa0;; les axes tournent, rien ne bouge sur le plan</translation>
    </message>
    <message>
        <source>Axis: click a point in the direction the site&apos;s +x axis runs from the origin.</source>
        <translation>Axe&#xa0;: cliquez sur un point dans la direction de l&apos;axe +x du site à partir de l&apos;origine.</translation>
    </message>
    <message>
        <source>Geo-reference…</source>
        <translation>Géoréférence…</translation>
    </message>
    <message>
        <source>Latitude and longitude of the site origin and the bearing of +y, for GIS exports</source>
        <translation>Latitude et longitude de l&apos;origine du site et azimut de +y, pour les exports SIG</translation>
    </message>
    <message>
        <source>type it</source>
        <translation>à saisir</translation>
    </message>
    <message>
        <source>Type the measured distance between the two points first.</source>
        <translation>Saisissez d&apos;abord la distance mesurée entre les deux points.</translation>
    </message>
    <message>
        <source>Type the measured distance between the two points.</source>
        <translation>Saisissez la distance mesurée entre les deux points.</translation>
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
        <translation>Géoréférence de %1</translation>
    </message>
    <message>
        <source>Place the site on the globe so GeoJSON and GeoPackage exports are in longitude and latitude (WGS 84). Give the latitude and longitude of the site origin (x = 0, y = 0) and the bearing of the site&apos;s +y axis, in degrees clockwise from north.</source>
        <translation>Placez le site sur le globe pour que les exports GeoJSON et GeoPackage soient en longitude et latitude (WGS 84). Indiquez la latitude et la longitude de l&apos;origine du site (x = 0, y = 0) et l&apos;azimut de l&apos;axe +y du site, en degrés dans le sens horaire depuis le nord.</translation>
    </message>
    <message>
        <source>Origin latitude:</source>
        <translation>Latitude de l&apos;origine&#xa0;:</translation>
    </message>
    <message>
        <source>Origin longitude:</source>
        <translation>Longitude de l&apos;origine&#xa0;:</translation>
    </message>
    <message>
        <source>Bearing of +y:</source>
        <translation>Azimut de +y&#xa0;:</translation>
    </message>
    <message>
        <source>Remove geo-reference</source>
        <translation>Supprimer la géoréférence</translation>
    </message>
</context>
<context>
    <name>lodestone::app::Language</name>
    <message>
        <source>System default</source>
        <translation>Langue du système</translation>
    </message>
</context>
<context>
    <name>lodestone::app::LocalizePage</name>
    <message>
        <source>log₁₀ posterior</source>
        <translation>log₁₀ a posteriori</translation>
    </message>
    <message>
        <source>Posterior probability of each cell, log scale; cells below 10⁻¹⁰ are not drawn.</source>
        <translation>Probabilité a posteriori de chaque cellule, en échelle logarithmique&#xa0;; les cellules en dessous de 10⁻¹⁰ ne sont pas dessinées.</translation>
    </message>
    <message>
        <source>Active sensor: %1</source>
        <translation>Capteur actif&#xa0;: %1</translation>
    </message>
    <message>
        <source>Active sensor (connect one on the Sensor page)</source>
        <translation>Capteur actif (connectez-en un sur la page Capteur)</translation>
    </message>
    <message>
        <source>Simulator walking “%1” at 1 m/s</source>
        <translation>Simulateur parcourant «&#xa0;%1&#xa0;» à 1 m/s</translation>
    </message>
    <message>
        <source>Simulator standing at a clicked point</source>
        <translation>Simulateur immobile en un point cliqué</translation>
    </message>
    <message>
        <source>Replay of “%1”</source>
        <translation>Relecture de «&#xa0;%1&#xa0;»</translation>
    </message>
    <message>
        <source>Click the plan to place the simulated device.</source>
        <translation>Cliquez sur le plan pour placer l&apos;appareil simulé.</translation>
    </message>
    <message>
        <source>Drag to pan, wheel to zoom, double-click to fit.</source>
        <translation>Faites glisser pour déplacer, molette pour zoomer, double-clic pour ajuster.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Comparing %1.&lt;/b&gt; %2</source>
        <translation>&lt;b&gt;Comparaison de %1.&lt;/b&gt; %2</translation>
    </message>
    <message>
        <source>Any room</source>
        <translation>Toute pièce</translation>
    </message>
    <message>
        <source>No sensor is connected: connect one on the Sensor page first.</source>
        <translation>Aucun capteur n&apos;est connecté&#xa0;: connectez-en d&apos;abord un sur la page Capteur.</translation>
    </message>
    <message>
        <source>the simulator holds the device level at a fixed heading, facing +y as in the survey</source>
        <translation>le simulateur maintient l&apos;appareil à plat avec un cap fixe, orienté vers +y comme lors du relevé</translation>
    </message>
    <message>
        <source>you declared the device held level facing +y, as in the survey</source>
        <translation>vous avez déclaré tenir l&apos;appareil à plat, orienté vers +y, comme lors du relevé</translation>
    </message>
    <message>
        <source>Restart</source>
        <translation>Redémarrer</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Démarrer</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Arrêté</translation>
    </message>
    <message>
        <source>Streaming from %1</source>
        <translation>Flux actif depuis %1</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Connexion à %1…</translation>
    </message>
    <message>
        <source>%1 failed</source>
        <translation>%1&#xa0;: échec</translation>
    </message>
    <message>
        <source>Replay finished (%1)</source>
        <translation>Relecture terminée (%1)</translation>
    </message>
    <message>
        <source>Stopped (%1)</source>
        <translation>Arrêté (%1)</translation>
    </message>
    <message>
        <source>The simulator reads the demo house&apos;s synthetic field; a replay plays a recorded walk of this site back with its ground truth.</source>
        <translation>Le simulateur lit le champ synthétique de la maison de démonstration&#xa0;; une relecture rejoue un parcours enregistré de ce site avec sa vérité terrain.</translation>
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
        <translation>Fréquence d&apos;échantillonnage du magnétomètre simulé</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Arrêter</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Ajuster</translation>
    </message>
    <message>
        <source>Show the whole site (or double-click the plan)</source>
        <translation>Afficher tout le site (ou double-cliquer sur le plan)</translation>
    </message>
    <message>
        <source>Source:</source>
        <translation>Source&#xa0;:</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Vitesse&#xa0;:</translation>
    </message>
    <message>
        <source>Rate:</source>
        <translation>Fréquence&#xa0;:</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>Automatique</translation>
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
        <translation>Écart type du modèle de mesure (article, sect. III-A&#xa0;: 2 µT)</translation>
    </message>
    <message>
        <source>Restrict the estimate to one room when it is known (paper, Table X)</source>
        <translation>Restreindre l&apos;estimation à une pièce lorsqu&apos;elle est connue (article, tableau X)</translation>
    </message>
    <message>
        <source>Orientation fixed as surveyed</source>
        <translation>Orientation fixe, comme lors du relevé</translation>
    </message>
    <message>
        <source>The device is held level facing +y, as during the survey, so X&apos;, Y&apos;, Z&apos; can be compared directly.</source>
        <translation>L&apos;appareil est tenu à plat, orienté vers +y, comme pendant le relevé, de sorte que X&apos;, Y&apos;, Z&apos; peuvent être comparés directement.</translation>
    </message>
    <message>
        <source>Weighted mean</source>
        <translation>Moyenne pondérée</translation>
    </message>
    <message>
        <source>Best cell</source>
        <translation>Meilleure cellule</translation>
    </message>
    <message>
        <source>Mean of %1 best</source>
        <translation>Moyenne des %1 meilleures</translation>
    </message>
    <message>
        <source>Weighted mean of all cells (paper, equation (8)); the most probable cell; or the weighted mean of the best cells. An ambiguous posterior pulls the weighted mean towards the middle of the site.</source>
        <translation>Moyenne pondérée de toutes les cellules (article, équation (8))&#xa0;; la cellule la plus probable&#xa0;; ou la moyenne pondérée des meilleures cellules. Une probabilité a posteriori ambiguë attire la moyenne pondérée vers le milieu du site.</translation>
    </message>
    <message>
        <source>Components:</source>
        <translation>Composantes&#xa0;:</translation>
    </message>
    <message>
        <source>Estimate:</source>
        <translation>Estimation&#xa0;:</translation>
    </message>
    <message>
        <source>σ:</source>
        <translation>σ&#xa0;:</translation>
    </message>
    <message>
        <source>Room:</source>
        <translation>Pièce&#xa0;:</translation>
    </message>
    <message>
        <source>Each reading is located on its own (the paper&apos;s Algorithm 1). Many places share the same field, so on a moving device the estimate can sit between them; the ellipse shows how unsure it is. To follow a walk, use tracking (lodestone-cli track: a particle filter with the device&apos;s motion).</source>
        <translation>Chaque mesure est localisée seule (l&apos;algorithme 1 de l&apos;article). Beaucoup d&apos;endroits partagent le même champ&#xa0;: sur un appareil en mouvement, l&apos;estimation peut se trouver entre eux&#xa0;; l&apos;ellipse montre son incertitude. Pour suivre un parcours, utilisez le suivi (lodestone-cli track&#xa0;: un filtre particulaire avec le mouvement de l&apos;appareil).</translation>
    </message>
</context>
<context>
    <name>lodestone::app::LocalizeReadout</name>
    <message>
        <source>Position:</source>
        <translation>Position&#xa0;:</translation>
    </message>
    <message>
        <source>Best cell:</source>
        <translation>Meilleure cellule&#xa0;:</translation>
    </message>
    <message>
        <source>95 % ellipse:</source>
        <translation>Ellipse à 95 %&#xa0;:</translation>
    </message>
    <message>
        <source>Database:</source>
        <translation>Base de données&#xa0;:</translation>
    </message>
    <message>
        <source>The fingerprints of the current site; choose the site in the tool bar.</source>
        <translation>Les empreintes du site actuel&#xa0;; choisissez le site dans la barre d&apos;outils.</translation>
    </message>
    <message>
        <source>Reading</source>
        <translation>Mesure</translation>
    </message>
    <message>
        <source>Database</source>
        <translation>Base de données</translation>
    </message>
    <message>
        <source>Δ</source>
        <translation>Δ</translation>
    </message>
    <message>
        <source>The last reading and the best-matching cell of the database, in µT; the bold rows are the components being compared.</source>
        <translation>La dernière mesure et la cellule de la base de données qui lui correspond le mieux, en µT&#xa0;; les lignes en gras sont les composantes comparées.</translation>
    </message>
    <message>
        <source>Now:</source>
        <translation>Actuelle&#xa0;:</translation>
    </message>
    <message>
        <source>Mean:</source>
        <translation>Moyenne&#xa0;:</translation>
    </message>
    <message>
        <source>Samples:</source>
        <translation>Échantillons&#xa0;:</translation>
    </message>
    <message>
        <source>Rate:</source>
        <translation>Fréquence&#xa0;:</translation>
    </message>
    <message>
        <source>Cost:</source>
        <translation>Coût&#xa0;:</translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation>Estimation</translation>
    </message>
    <message>
        <source>Reading vs database [µT]</source>
        <translation>Mesure et base de données [µT]</translation>
    </message>
    <message>
        <source>Error to the true position</source>
        <translation>Erreur par rapport à la position réelle</translation>
    </message>
    <message>
        <source>Processing</source>
        <translation>Traitement</translation>
    </message>
    <message>
        <source>estimate</source>
        <translation>estimation</translation>
    </message>
    <message>
        <source>recent estimates</source>
        <translation>estimations récentes</translation>
    </message>
    <message>
        <source>95 % uncertainty</source>
        <translation>incertitude à 95 %</translation>
    </message>
    <message>
        <source>best cells</source>
        <translation>meilleures cellules</translation>
    </message>
    <message>
        <source>true position</source>
        <translation>position réelle</translation>
    </message>
    <message>
        <source>true track</source>
        <translation>trajectoire réelle</translation>
    </message>
    <message numerus="yes">
        <source>%1, %n cell(s); comparing %2, σ %3 µT</source>
        <translation>
            <numerusform>%1, %n cellule&#xa0;; comparaison de %2, σ %3 µT</numerusform>
            <numerusform>%1, %n cellules&#xa0;; comparaison de %2, σ %3 µT</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 (%2 not localized)</source>
        <translation>%1 (%2 non localisés)</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>%1 µs per sample</source>
        <translation>%1 µs par échantillon</translation>
    </message>
    <message>
        <source>Waiting for samples…</source>
        <translation>En attente d&apos;échantillons…</translation>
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
        <translation>(%1, %2) dans %3</translation>
    </message>
    <message>
        <source>semi-axes %1 × %2 m, %3°</source>
        <translation>demi-axes %1 × %2 m, %3°</translation>
    </message>
    <message numerus="yes">
        <source>%1 over %n sample(s)</source>
        <translation>
            <numerusform>%1 sur %n échantillon</numerusform>
            <numerusform>%1 sur %n échantillons</numerusform>
        </translation>
    </message>
    <message>
        <source>unknown: the source gives no true position</source>
        <translation>inconnue&#xa0;: la source ne fournit pas de position réelle</translation>
    </message>
    <message>
        <source>⚠ Off the map: even the best match is %1 σ away. Outside the surveyed area, an uncalibrated sensor, or a changed room?</source>
        <translation>⚠ Hors carte&#xa0;: même la meilleure correspondance est à %1 σ. Hors de la zone relevée, capteur non étalonné ou pièce modifiée&#xa0;?</translation>
    </message>
    <message>
        <source>✓ The reading fits the map: best match within %1 σ.</source>
        <translation>✓ La mesure concorde avec la carte&#xa0;: meilleure correspondance à moins de %1 σ.</translation>
    </message>
    <message>
        <source>⚠ Outside the map&apos;s band: F differs from the Gaussian-process map at the best match by %1 sd. Has the room changed since the survey, or does the sensor have an offset?</source>
        <translation>⚠ Hors de la bande de la carte&#xa0;: F s&apos;écarte de la carte par processus gaussien de %1 écarts-types au meilleur appariement. La pièce a-t-elle changé depuis le relevé, ou le capteur a-t-il un décalage&#xa0;?</translation>
    </message>
</context>
<context>
    <name>lodestone::app::MainWindow</name>
    <message>
        <source>Site</source>
        <translation>Site</translation>
    </message>
    <message>
        <source>Site: </source>
        <translation>Site&#xa0;: </translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Capteur</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Étalonnage</translation>
    </message>
    <message>
        <source>Floor plan</source>
        <translation>Plan d&apos;étage</translation>
    </message>
    <message>
        <source>Survey</source>
        <translation>Relevé</translation>
    </message>
    <message>
        <source>Evaluation</source>
        <translation>Évaluation</translation>
    </message>
    <message>
        <source>Routes</source>
        <translation>Itinéraires</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Rapport</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation>Statistiques</translation>
    </message>
    <message>
        <source>Localize</source>
        <translation>Localisation</translation>
    </message>
    <message>
        <source>SLAM</source>
        <translation>SLAM</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Ouvrir…</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Enregistrer &amp;sous…</translation>
    </message>
    <message>
        <source>This build of Lodestone cannot read or write project files.</source>
        <translation>Cette version de Lodestone ne peut ni lire ni écrire de fichiers de projet.</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Paramètres</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Langue</translation>
    </message>
    <message>
        <source>Lodestone will use %1 the next time it starts.</source>
        <translation>Lodestone utilisera %1 au prochain démarrage.</translation>
    </message>
    <message>
        <source>Cannot open project</source>
        <translation>Impossible d&apos;ouvrir le projet</translation>
    </message>
    <message>
        <source>Open project</source>
        <translation>Ouvrir un projet</translation>
    </message>
    <message>
        <source>Save project as</source>
        <translation>Enregistrer le projet sous</translation>
    </message>
    <message>
        <source>Cannot save project</source>
        <translation>Impossible d&apos;enregistrer le projet</translation>
    </message>
    <message>
        <source>%1 — Lodestone</source>
        <translation>%1 — Lodestone</translation>
    </message>
    <message>
        <source>No site</source>
        <translation>Aucun site</translation>
    </message>
    <message>
        <source>Site %1 — 1 fingerprint</source>
        <translation>Site %1 — 1 empreinte</translation>
    </message>
    <message>
        <source>Site %1 — %2 fingerprints</source>
        <translation>Site %1 — %2 empreintes</translation>
    </message>
    <message>
        <source>&amp;Export database…</source>
        <translation>&amp;Exporter la base de données…</translation>
    </message>
    <message>
        <source>Write the current site&apos;s fingerprints as CSV, JSON, GeoJSON or GeoPackage</source>
        <translation>Écrire les empreintes du site courant en CSV, JSON, GeoJSON ou GeoPackage</translation>
    </message>
    <message>
        <source>Cannot export the database</source>
        <translation>Impossible d&apos;exporter la base de données</translation>
    </message>
    <message>
        <source>The project has no site.</source>
        <translation>Le projet n&apos;a aucun site.</translation>
    </message>
    <message>
        <source>Export database</source>
        <translation>Exporter la base de données</translation>
    </message>
    <message>
        <source>Database exported</source>
        <translation>Base de données exportée</translation>
    </message>
</context>
<context>
    <name>lodestone::app::ReportPage</name>
    <message>
        <source>Leave one out</source>
        <translation>Exclure le point testé</translation>
    </message>
    <message>
        <source>Include self (paper)</source>
        <translation>Inclure le point testé (article)</translation>
    </message>
    <message>
        <source>Tables IX and X: whether each test fingerprint is left out of the database it is located against</source>
        <translation>Tableaux IX et X&#xa0;: si chaque empreinte de test est exclue ou non de la base de données par rapport à laquelle elle est localisée</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>every sample</source>
        <translation>chaque échantillon</translation>
    </message>
    <message>
        <source>Table XI: one route point per interval</source>
        <translation>Tableau XI&#xa0;: un point d&apos;itinéraire par intervalle</translation>
    </message>
    <message>
        <source>Update report</source>
        <translation>Mettre à jour le rapport</translation>
    </message>
    <message>
        <source>Export PDF…</source>
        <translation>Exporter en PDF…</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Exporter en CSV…</translation>
    </message>
    <message>
        <source>Protocol:</source>
        <translation>Protocole&#xa0;:</translation>
    </message>
    <message>
        <source>σ:</source>
        <translation>σ&#xa0;:</translation>
    </message>
    <message>
        <source>Route points:</source>
        <translation>Points d&apos;itinéraire&#xa0;:</translation>
    </message>
    <message>
        <source>Error CDF of:</source>
        <translation>CDF de l&apos;erreur pour&#xa0;:</translation>
    </message>
    <message>
        <source>Evaluating %1…</source>
        <translation>Évaluation de %1…</translation>
    </message>
    <message>
        <source>The project or a setting changed: press Update report.</source>
        <translation>Le projet ou un paramètre a changé&#xa0;: cliquez sur Mettre à jour le rapport.</translation>
    </message>
    <message numerus="yes">
        <source>Report of %n site(s)</source>
        <translation>
            <numerusform>Rapport de %n site</numerusform>
            <numerusform>Rapport de %n sites</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source> and %n route(s).</source>
        <translation>
            <numerusform> et %n itinéraire.</numerusform>
            <numerusform> et %n itinéraires.</numerusform>
        </translation>
    </message>
    <message>
        <source>Wrote %1.</source>
        <translation>%1 enregistré.</translation>
    </message>
    <message>
        <source>Wrote %1 and %2.</source>
        <translation>%1 et %2 enregistrés.</translation>
    </message>
    <message>
        <source>Export report as PDF</source>
        <translation>Exporter le rapport en PDF</translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation>Fichiers PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Cannot export the report</source>
        <translation>Impossible d&apos;exporter le rapport</translation>
    </message>
    <message>
        <source>Export report tables as CSV</source>
        <translation>Exporter les tableaux du rapport en CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Fichiers CSV (*.csv)</translation>
    </message>
</context>
<context>
    <name>lodestone::app::RoutesPage</name>
    <message>
        <source>route</source>
        <translation>itinéraire</translation>
    </message>
    <message>
        <source>fingerprint at the same position</source>
        <translation>empreinte à la même position</translation>
    </message>
    <message>
        <source>Distance along the route [m]</source>
        <translation>Distance le long de l&apos;itinéraire [m]</translation>
    </message>
    <message>
        <source>Standard deviation of the measurement model&apos;s Gaussian kernel (paper, Sec. III-A: 2 µT)</source>
        <translation>Écart type du noyau gaussien du modèle de mesure (article, sect. III-A&#xa0;: 2 µT)</translation>
    </message>
    <message>
        <source>Route:</source>
        <translation>Itinéraire&#xa0;:</translation>
    </message>
    <message>
        <source>σ:</source>
        <translation>σ&#xa0;:</translation>
    </message>
    <message>
        <source>Map shows:</source>
        <translation>La carte montre&#xa0;:</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#143cdc&apos;&gt;━ true route&lt;/span&gt; &amp;nbsp; &lt;span style=&apos;color:#00a028&apos;&gt;━ estimated route&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#143cdc&apos;&gt;━ itinéraire réel&lt;/span&gt; &amp;nbsp; &lt;span style=&apos;color:#00a028&apos;&gt;━ itinéraire estimé&lt;/span&gt;</translation>
    </message>
    <message>
        <source>Component:</source>
        <translation>Composante&#xa0;:</translation>
    </message>
    <message>
        <source>Route estimation (paper, Table XI)</source>
        <translation>Estimation d&apos;itinéraire (article, tableau XI)</translation>
    </message>
    <message>
        <source>Field along the route and in the fingerprint map (Figure 15)</source>
        <translation>Champ le long de l&apos;itinéraire et dans la carte des empreintes (figure 15)</translation>
    </message>
    <message>
        <source>True and estimated route (Figure 16)</source>
        <translation>Itinéraire réel et estimé (figure 16)</translation>
    </message>
    <message>
        <source>room known, %1</source>
        <translation>pièce connue, %1</translation>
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
        <translation>%1 le long de l&apos;itinéraire</translation>
    </message>
    <message>
        <source>No route point lies within %1 m of a fingerprint.</source>
        <translation>Aucun point d&apos;itinéraire n&apos;est à moins de %1 m d&apos;une empreinte.</translation>
    </message>
    <message>
        <source>The route has no %1 readings.</source>
        <translation>L&apos;itinéraire ne contient aucune mesure de %1.</translation>
    </message>
    <message>
        <source>Correlation of %1: r = %2. Mean over X&apos;, Y&apos;, Z&apos;: %3 (the paper: 0.93). %4 route points matched to the fingerprint within %5 m, %6 farther left out.</source>
        <translation>Corrélation de %1&#xa0;: r = %2. Moyenne sur X&apos;, Y&apos;, Z&apos;&#xa0;: %3 (l&apos;article&#xa0;: 0,93). %4 points d&apos;itinéraire associés à l&apos;empreinte à moins de %5 m, %6 plus éloignés écartés.</translation>
    </message>
</context>
<context>
    <name>lodestone::app::SensorConnectPanel</name>
    <message>
        <source>Serial port (USB)</source>
        <translation>Port série (USB)</translation>
    </message>
    <message>
        <source>Bluetooth classic (SPP)</source>
        <translation>Bluetooth classique (SPP)</translation>
    </message>
    <message>
        <source>Bluetooth Low Energy</source>
        <translation>Bluetooth Low Energy</translation>
    </message>
    <message>
        <source>Replay a recording</source>
        <translation>Rejouer un enregistrement</translation>
    </message>
    <message>
        <source>Simulator (demo house)</source>
        <translation>Simulateur (maison de démonstration)</translation>
    </message>
    <message>
        <source>The source as lodestone-cli --source takes it; you may edit it before connecting.</source>
        <translation>La source telle que lodestone-cli --source l&apos;accepte&#xa0;; vous pouvez la modifier avant de vous connecter.</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Connecter</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Déconnecter</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Source</translation>
    </message>
    <message>
        <source>Source URI</source>
        <translation>URI de la source</translation>
    </message>
    <message>
        <source>Choose a device first.</source>
        <translation>Choisissez d&apos;abord un appareil.</translation>
    </message>
    <message>
        <source>Pick a listed port or type any device path, e.g. /dev/pts/3.</source>
        <translation>Choisissez un port de la liste ou saisissez le chemin d&apos;un périphérique, p. ex. /dev/pts/3.</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Actualiser</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Port</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>Débit (bauds)</translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation>Protocole</translation>
    </message>
    <message>
        <source>Scan</source>
        <translation>Rechercher</translation>
    </message>
    <message>
        <source>Looks for Bluetooth devices for %1 s.</source>
        <translation>Recherche des appareils Bluetooth pendant %1 s.</translation>
    </message>
    <message>
        <source>devices found:</source>
        <translation>appareils trouvés&#xa0;:</translation>
    </message>
    <message>
        <source>Address</source>
        <translation>Adresse</translation>
    </message>
    <message>
        <source>Nordic Thingy:52 (motion service)</source>
        <translation>Nordic Thingy:52 (service de mouvement)</translation>
    </message>
    <message>
        <source>Nordic UART (text lines)</source>
        <translation>Nordic UART (lignes de texte)</translation>
    </message>
    <message>
        <source>Profile</source>
        <translation>Profil</translation>
    </message>
    <message>
        <source>a raw log or walk CSV</source>
        <translation>un journal brut ou un CSV de parcours</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Parcourir…</translation>
    </message>
    <message>
        <source>real time</source>
        <translation>temps réel</translation>
    </message>
    <message>
        <source>4 × faster</source>
        <translation>4 × plus rapide</translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation>aussi vite que possible</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Fichier</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Vitesse</translation>
    </message>
    <message>
        <source>Recordings (*.log *.csv *.txt);;All files (*)</source>
        <translation>Enregistrements (*.log *.csv *.txt);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>Fréquence</translation>
    </message>
    <message>
        <source>Noise (σ)</source>
        <translation>Bruit (σ)</translation>
    </message>
    <message>
        <source>A still sensor in the demo house&apos;s field.</source>
        <translation>Un capteur immobile dans le champ de la maison de démonstration.</translation>
    </message>
    <message numerus="yes">
        <source>Bluetooth scan finished: %n device(s).</source>
        <translation>
            <numerusform>Recherche Bluetooth terminée&#xa0;: %n appareil.</numerusform>
            <numerusform>Recherche Bluetooth terminée&#xa0;: %n appareils.</numerusform>
        </translation>
    </message>
    <message>
        <source>Scanning for Bluetooth devices…</source>
        <translation>Recherche d&apos;appareils Bluetooth…</translation>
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
        <translation>Test statique</translation>
    </message>
    <message>
        <source>Interference test</source>
        <translation>Test d&apos;interférence</translation>
    </message>
    <message>
        <source>Static test done: %1 samples.</source>
        <translation>Test statique terminé&#xa0;: %1 échantillons.</translation>
    </message>
    <message>
        <source> samples</source>
        <translation> échantillons</translation>
    </message>
    <message>
        <source>what is tested, e.g. “desk, no hand contact”</source>
        <translation>ce qui est testé, p. ex. «&#xa0;bureau, sans contact de la main&#xa0;»</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Démarrer</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>%v / %m samples</source>
        <translation>%v / %m échantillons</translation>
    </message>
    <message>
        <source>N:</source>
        <translation>N&#xa0;:</translation>
    </message>
    <message>
        <source>Hold the sensor still, away from metal and electronics, during the test.</source>
        <translation>Tenez le capteur immobile, loin du métal et de l&apos;électronique, pendant le test.</translation>
    </message>
    <message>
        <source>Use as reference</source>
        <translation>Utiliser comme référence</translation>
    </message>
    <message>
        <source>Compare the next run with this one (Table V: reference ÷ run × 100 %).</source>
        <translation>Comparer le prochain essai à celui-ci (tableau V&#xa0;: référence ÷ essai × 100 %).</translation>
    </message>
    <message>
        <source>Load reference…</source>
        <translation>Charger une référence…</translation>
    </message>
    <message>
        <source>Clear reference</source>
        <translation>Effacer la référence</translation>
    </message>
    <message>
        <source>Save result…</source>
        <translation>Enregistrer le résultat…</translation>
    </message>
    <message>
        <source>This run is now the reference; run the test again to compare.</source>
        <translation>Cet essai est maintenant la référence&#xa0;; relancez le test pour comparer.</translation>
    </message>
    <message>
        <source>Load a static test</source>
        <translation>Charger un test statique</translation>
    </message>
    <message>
        <source>Save the static test</source>
        <translation>Enregistrer le test statique</translation>
    </message>
    <message>
        <source>An event ends when the deviation falls below threshold − hysteresis.</source>
        <translation>Un événement se termine lorsque l&apos;écart redescend sous seuil − hystérésis.</translation>
    </message>
    <message>
        <source>vector |B − B₀|</source>
        <translation>vecteur |B − B₀|</translation>
    </message>
    <message>
        <source>total intensity |F − F₀|</source>
        <translation>intensité totale |F − F₀|</translation>
    </message>
    <message>
        <source>Baseline</source>
        <translation>Ligne de base</translation>
    </message>
    <message>
        <source>Threshold</source>
        <translation>Seuil</translation>
    </message>
    <message>
        <source>Hysteresis</source>
        <translation>Hystérésis</translation>
    </message>
    <message>
        <source>Deviation of</source>
        <translation>Écart de</translation>
    </message>
    <message>
        <source>Take baseline and watch</source>
        <translation>Prendre la ligne de base et surveiller</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Arrêter</translation>
    </message>
    <message>
        <source>Save report…</source>
        <translation>Enregistrer le rapport…</translation>
    </message>
    <message>
        <source> cm/s</source>
        <translation> cm/s</translation>
    </message>
    <message>
        <source>Table VI: the object&apos;s approach speed, for the range at which it started to interfere.</source>
        <translation>Tableau VI&#xa0;: vitesse d&apos;approche de l&apos;objet, pour la distance à laquelle il a commencé à perturber le capteur.</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>When the object reached the sensor, in seconds after the baseline.</source>
        <translation>Moment où l&apos;objet a atteint le capteur, en secondes après la ligne de base.</translation>
    </message>
    <message>
        <source>Approach</source>
        <translation>Approche</translation>
    </message>
    <message>
        <source>contact at</source>
        <translation>contact à</translation>
    </message>
    <message>
        <source>Save the interference report</source>
        <translation>Enregistrer le rapport d&apos;interférence</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>%1 enregistré.</translation>
    </message>
    <message>
        <source>Static test running: keep the sensor still.</source>
        <translation>Test statique en cours&#xa0;: gardez le capteur immobile.</translation>
    </message>
    <message>
        <source>Cannot save the static test: %1</source>
        <translation>Impossible d&apos;enregistrer le test statique&#xa0;: %1</translation>
    </message>
    <message>
        <source>Saved the static test to %1.</source>
        <translation>Test statique enregistré dans %1.</translation>
    </message>
    <message>
        <source>Cannot load the static test: %1</source>
        <translation>Impossible de charger le test statique&#xa0;: %1</translation>
    </message>
    <message>
        <source>Reference loaded: %1.</source>
        <translation>Référence chargée&#xa0;: %1.</translation>
    </message>
    <message>
        <source>Taking the baseline: keep objects away from the sensor.</source>
        <translation>Prise de la ligne de base&#xa0;: gardez les objets éloignés du capteur.</translation>
    </message>
    <message>
        <source>Restart</source>
        <translation>Redémarrer</translation>
    </message>
    <message>
        <source>Reference: %1 (%2 samples). Δ columns as the paper&apos;s Table V: reference ÷ this run × 100 %.</source>
        <translation>Référence&#xa0;: %1 (%2 échantillons). Colonnes Δ comme dans le tableau V de l&apos;article&#xa0;: référence ÷ cet essai × 100 %.</translation>
    </message>
    <message>
        <source>No reference: use a run or load a saved one to compare two runs or two sensors.</source>
        <translation>Aucune référence&#xa0;: utilisez un essai ou chargez-en un enregistré pour comparer deux essais ou deux capteurs.</translation>
    </message>
    <message>
        <source>Not running</source>
        <translation>À l&apos;arrêt</translation>
    </message>
    <message>
        <source>Take a baseline with the sensor still, then bring the object closer.</source>
        <translation>Prenez une ligne de base avec le capteur immobile, puis approchez l&apos;objet.</translation>
    </message>
    <message>
        <source>Baseline %1 %</source>
        <translation>Ligne de base %1 %</translation>
    </message>
    <message>
        <source>Keep objects away from the sensor.</source>
        <translation>Gardez les objets éloignés du capteur.</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Aucune perturbation</translation>
    </message>
    <message>
        <source>Stopped (clear)</source>
        <translation>Arrêté (aucune perturbation)</translation>
    </message>
    <message>
        <source>Interference</source>
        <translation>Interférence</translation>
    </message>
    <message>
        <source>Stopped (interference)</source>
        <translation>Arrêté (interférence)</translation>
    </message>
    <message>
        <source>Deviation %1 %2 (max %3 %2); baseline F %4 ± %5 %2</source>
        <translation>Écart %1 %2 (max %3 %2)&#xa0;; ligne de base F %4 ± %5 %2</translation>
    </message>
    <message>
        <source>range ≈ %1 cm</source>
        <translation>distance ≈ %1 cm</translation>
    </message>
    <message>
        <source>range: needs an event, a speed and a contact time</source>
        <translation>distance&#xa0;: nécessite un événement, une vitesse et un instant de contact</translation>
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
        <translation>X′, Y′, Z′ (repère du capteur)</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>temps (s)</translation>
    </message>
    <message>
        <source>field (%1)</source>
        <translation>champ (%1)</translation>
    </message>
    <message>
        <source>F, total intensity</source>
        <translation>F, intensité totale</translation>
    </message>
    <message>
        <source>F (%1)</source>
        <translation>F (%1)</translation>
    </message>
    <message>
        <source>Y′ against X′</source>
        <translation>Y′ en fonction de X′</translation>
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
        <translation>Tournez le capteur à plat sur la table&#xa0;: sans décalage de fer dur, les points se trouvent sur un cercle centré sur l&apos;origine.</translation>
    </message>
</context>
<context>
    <name>lodestone::app::SensorPage</name>
    <message>
        <source>Sensor</source>
        <translation>Capteur</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation>Statistiques</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>En direct</translation>
    </message>
    <message>
        <source>Diagnostics (paper, Sec. II-A)</source>
        <translation>Diagnostics (article, sect. II-A)</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>Impossible d&apos;ouvrir %1&#xa0;: %2</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>Ouverture de %1…</translation>
    </message>
    <message>
        <source>Streaming from %1.</source>
        <translation>Flux actif depuis %1.</translation>
    </message>
    <message>
        <source>Disconnected.</source>
        <translation>Déconnecté.</translation>
    </message>
    <message>
        <source>No sensor connected</source>
        <translation>Aucun capteur connecté</translation>
    </message>
    <message>
        <source>Streaming</source>
        <translation>Flux actif</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>Connexion…</translation>
    </message>
    <message>
        <source>Disconnected</source>
        <translation>Déconnecté</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Erreur</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>Opening</source>
        <translation>Ouverture</translation>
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
        <translation>Odométrie seule</translation>
    </message>
    <message>
        <source>RatSLAM experience map</source>
        <translation>Carte d&apos;expériences RatSLAM</translation>
    </message>
    <message>
        <source>odometry only</source>
        <translation>odométrie seule</translation>
    </message>
    <message>
        <source>RatSLAM path</source>
        <translation>trajectoire RatSLAM</translation>
    </message>
    <message>
        <source>link</source>
        <translation>lien</translation>
    </message>
    <message>
        <source>experience</source>
        <translation>expérience</translation>
    </message>
    <message>
        <source>current experience</source>
        <translation>expérience actuelle</translation>
    </message>
    <message>
        <source>ground truth (rigidly aligned)</source>
        <translation>vérité terrain (alignée rigidement)</translation>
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
        <translation>apparié ou nouveau</translation>
    </message>
    <message>
        <source>false match (&gt; 1 m apart)</source>
        <translation>fausse correspondance (&gt; 1 m d&apos;écart)</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>temps (s)</translation>
    </message>
    <message>
        <source>false match (&gt; 1 m apart): %1</source>
        <translation>fausse correspondance (&gt; 1 m d&apos;écart)&#xa0;: %1</translation>
    </message>
    <message>
        <source>false matches: no ground truth</source>
        <translation>fausses correspondances&#xa0;: pas de vérité terrain</translation>
    </message>
</context>
<context>
    <name>lodestone::app::SlamPage</name>
    <message>
        <source>Input</source>
        <translation>Entrée</translation>
    </message>
    <message>
        <source>What RatSLAM runs on: the simulated robot in the demo house, a walk of the current site, or a walk CSV file.</source>
        <translation>Ce sur quoi RatSLAM fonctionne&#xa0;: le robot simulé dans la maison de démonstration, un parcours du site actuel ou un fichier CSV de parcours.</translation>
    </message>
    <message>
        <source>Odometry</source>
        <translation>Odométrie</translation>
    </message>
    <message>
        <source>wheel v, w columns</source>
        <translation>colonnes de roues v, w</translation>
    </message>
    <message>
        <source>pedestrian dead reckoning</source>
        <translation>navigation à l&apos;estime piétonne</translation>
    </message>
    <message>
        <source>ground truth + noise (simulated)</source>
        <translation>vérité terrain + bruit (simulé)</translation>
    </message>
    <message>
        <source>Odometry of a replayed walk: its v, w columns, steps detected on its accelerometer, or simulated from its ground truth with the Kok-Solin noise and bias model (labelled as simulated in every export).</source>
        <translation>Odométrie d&apos;un parcours rejoué&#xa0;: ses colonnes v, w, les pas détectés sur son accéléromètre, ou simulée à partir de sa vérité terrain avec le modèle de bruit et de biais de Kok-Solin (indiquée comme simulée dans chaque export).</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Exécution</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Démarrer</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Pas suivant</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Réinitialiser</translation>
    </message>
    <message>
        <source>Run one step (one sample) of RatSLAM.</source>
        <translation>Exécuter un pas (un échantillon) de RatSLAM.</translation>
    </message>
    <message>
        <source>Back to step 0 with the parameters shown.</source>
        <translation>Revenir au pas 0 avec les paramètres affichés.</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Vitesse</translation>
    </message>
    <message>
        <source>real time</source>
        <translation>temps réel</translation>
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
        <translation>aussi vite que possible</translation>
    </message>
    <message>
        <source>Export run…</source>
        <translation>Exporter l&apos;exécution…</translation>
    </message>
    <message>
        <source>Write the experience map (JSON, CSV), trajectories, template and experience ids over time, the parameters and the summary into a folder.</source>
        <translation>Écrire dans un dossier la carte d&apos;expériences (JSON, CSV), les trajectoires, les identifiants de modèle et d&apos;expérience au cours du temps, les paramètres et le résumé.</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Paramètres</translation>
    </message>
    <message>
        <source>Changed parameters apply at Reset.</source>
        <translation>Les paramètres modifiés s&apos;appliquent à la réinitialisation.</translation>
    </message>
    <message>
        <source>View templates over time</source>
        <translation>Modèles de vue au cours du temps</translation>
    </message>
    <message>
        <source>template id</source>
        <translation>identifiant de modèle</translation>
    </message>
    <message>
        <source>Experiences over time</source>
        <translation>Expériences au cours du temps</translation>
    </message>
    <message>
        <source>experience id</source>
        <translation>identifiant d&apos;expérience</translation>
    </message>
    <message>
        <source>State</source>
        <translation>État</translation>
    </message>
    <message>
        <source>Pose cell activity summed over heading (x right, y up; wraps on both axes).</source>
        <translation>Activité des cellules de pose sommée sur le cap (x vers la droite, y vers le haut&#xa0;; bouclage sur les deux axes).</translation>
    </message>
    <message>
        <source>Pose cells (x-y, summed over θ)</source>
        <translation>Cellules de pose (x-y, sommées sur θ)</translation>
    </message>
    <message>
        <source>Parameters not accepted: %1</source>
        <translation>Paramètres refusés&#xa0;: %1</translation>
    </message>
    <message>
        <source>Demo robot: 4 laps of the house</source>
        <translation>Robot de démonstration&#xa0;: 4 tours de la maison</translation>
    </message>
    <message>
        <source>Demo robot, paper %1</source>
        <translation>Robot de démonstration, article %1</translation>
    </message>
    <message>
        <source>Walk: %1</source>
        <translation>Parcours&#xa0;: %1</translation>
    </message>
    <message>
        <source>Walk CSV file…</source>
        <translation>Fichier CSV de parcours…</translation>
    </message>
    <message>
        <source>Live sensor (unavailable)</source>
        <translation>Capteur en direct (indisponible)</translation>
    </message>
    <message>
        <source>Open walk CSV</source>
        <translation>Ouvrir un CSV de parcours</translation>
    </message>
    <message>
        <source>Walk CSV (*.csv)</source>
        <translation>CSV de parcours (*.csv)</translation>
    </message>
    <message>
        <source>4 laps through the house</source>
        <translation>4 tours de la maison</translation>
    </message>
    <message>
        <source>Demo robot: %1 at 0.5 m/s, 5 Hz; wheel odometry with noise and a gyro that over-reads turns by 5 %. Ground truth known.</source>
        <translation>Robot de démonstration&#xa0;: %1 à 0,5 m/s, 5 Hz&#xa0;; odométrie des roues bruitée et gyroscope qui surestime les virages de 5 %. Vérité terrain connue.</translation>
    </message>
    <message>
        <source>%1: %2 samples, odometry %3%4</source>
        <translation>%1&#xa0;: %2 échantillons, odométrie %3%4</translation>
    </message>
    <message>
        <source>Walk CSV: %1 (choose again to open another)</source>
        <translation>CSV de parcours&#xa0;: %1 (choisissez à nouveau pour en ouvrir un autre)</translation>
    </message>
    <message>
        <source>Exported the run (map, trajectories, matches, parameters, summary) to %1</source>
        <translation>Exécution exportée (carte, trajectoires, correspondances, paramètres, résumé) vers %1</translation>
    </message>
    <message>
        <source>Export RatSLAM run to folder</source>
        <translation>Exporter l&apos;exécution RatSLAM vers un dossier</translation>
    </message>
    <message>
        <source>Restart</source>
        <translation>Redémarrer</translation>
    </message>
    <message>
        <source>step %1 of %2
templates %3
experiences %4
links %5
loop closures %6</source>
        <translation>pas %1 sur %2
modèles %3
expériences %4
liens %5
fermetures de boucle %6</translation>
    </message>
    <message>
        <source>
false matches %1 %
ATE odometry %2 m
ATE RatSLAM %3 m</source>
        <translation>
fausses correspondances %1 %
ATE odométrie %2 m
ATE RatSLAM %3 m</translation>
    </message>
    <message>
        <source>
no ground truth:
no trajectory error</source>
        <translation>
pas de vérité terrain&#xa0;:
pas d&apos;erreur de trajectoire</translation>
    </message>
    <message>
        <source>
%1 steps moved &gt; 1 cell</source>
        <translation>
%1 pas avec déplacement &gt; 1 cellule</translation>
    </message>
</context>
<context>
    <name>lodestone::app::SlamParamsPanel</name>
    <message>
        <source>&lt;b&gt;Table XII&lt;/b&gt; (paper defaults)</source>
        <translation>&lt;b&gt;Tableau XII&lt;/b&gt; (valeurs par défaut de l&apos;article)</translation>
    </message>
    <message>
        <source>Match threshold</source>
        <translation>Seuil de correspondance</translation>
    </message>
    <message>
        <source>Local view: a new view template is made when the best match weight (product of Gaussian kernels over the field components) is below this. Paper: 0.5.</source>
        <translation>Vue locale&#xa0;: un nouveau modèle de vue est créé lorsque le poids de la meilleure correspondance (produit de noyaux gaussiens sur les composantes du champ) est inférieur à cette valeur. Article&#xa0;: 0,5.</translation>
    </message>
    <message>
        <source>Recency (samples)</source>
        <translation>Récence (échantillons)</translation>
    </message>
    <message>
        <source>Templates created within this many samples are not match candidates, so the reading just taken does not match itself (40 samples = 8 s at 5 Hz). Paper: 40.</source>
        <translation>Les modèles créés depuis moins de ce nombre d&apos;échantillons ne sont pas candidats à la correspondance, afin que la mesure qui vient d&apos;être prise ne corresponde pas à elle-même (40 échantillons = 8 s à 5 Hz). Article&#xa0;: 40.</translation>
    </message>
    <message>
        <source>Pose cells x-y</source>
        <translation>Cellules de pose x-y</translation>
    </message>
    <message>
        <source>Number of pose cells along x and along y; the network wraps, so the space covered is this times the cell size. Paper: 37.</source>
        <translation>Nombre de cellules de pose selon x et selon y&#xa0;; le réseau boucle sur lui-même, donc l&apos;espace couvert vaut ce nombre fois la taille de cellule. Article&#xa0;: 37.</translation>
    </message>
    <message>
        <source>Injection energy</source>
        <translation>Énergie d&apos;injection</translation>
    </message>
    <message>
        <source>Energy a matched view template injects at the pose cells it was remembered with; larger values snap the packet faster but also to false matches. Paper: 0.03.</source>
        <translation>Énergie qu&apos;un modèle de vue apparié injecte dans les cellules de pose auxquelles il a été mémorisé&#xa0;; des valeurs plus grandes recentrent le paquet plus vite, mais aussi sur de fausses correspondances. Article&#xa0;: 0,03.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Local view&lt;/b&gt;</source>
        <translation>&lt;b&gt;Vue locale&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Kernel sigma (µT)</source>
        <translation>Sigma du noyau (µT)</translation>
    </message>
    <message>
        <source>Standard deviation of the Gaussian kernel comparing a reading with a template, per component. Paper: 0.67 µT.</source>
        <translation>Écart type du noyau gaussien comparant une mesure à un modèle, par composante. Article&#xa0;: 0,67 µT.</translation>
    </message>
    <message>
        <source>X&apos;, Y&apos;, Z&apos; (paper)</source>
        <translation>X&apos;, Y&apos;, Z&apos; (article)</translation>
    </message>
    <message>
        <source>H, Z (heading-invariant)</source>
        <translation>H, Z (indépendant du cap)</translation>
    </message>
    <message>
        <source>F, H, Z (heading-invariant)</source>
        <translation>F, H, Z (indépendant du cap)</translation>
    </message>
    <message>
        <source>F only</source>
        <translation>F seul</translation>
    </message>
    <message>
        <source>What a template holds: the sensor-frame components of the paper&apos;s eq. (7), or the tilt-compensated horizontal and vertical intensities, which do not change with the device&apos;s heading (hand-held devices).</source>
        <translation>Contenu d&apos;un modèle&#xa0;: les composantes dans le repère du capteur de l&apos;équation (7) de l&apos;article, ou les intensités horizontale et verticale compensées en inclinaison, qui ne varient pas avec le cap de l&apos;appareil (appareils tenus à la main).</translation>
    </message>
    <message>
        <source>Components</source>
        <translation>Composantes</translation>
    </message>
    <message>
        <source>Sequence length</source>
        <translation>Longueur de séquence</translation>
    </message>
    <message>
        <source>Readings per template, resampled by distance travelled (1 = a single reading, the paper). Longer sequences are more distinctive.</source>
        <translation>Mesures par modèle, rééchantillonnées selon la distance parcourue (1 = une seule mesure, comme l&apos;article). Les séquences plus longues sont plus distinctives.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Pose cells and experience map&lt;/b&gt;</source>
        <translation>&lt;b&gt;Cellules de pose et carte d&apos;expériences&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Cell size (m)</source>
        <translation>Taille de cellule (m)</translation>
    </message>
    <message>
        <source>Metres per pose cell in x and y; one step should move the packet at most one cell.</source>
        <translation>Mètres par cellule de pose en x et en y&#xa0;; un pas doit déplacer le paquet d&apos;au plus une cellule.</translation>
    </message>
    <message>
        <source>Pose cells θ</source>
        <translation>Cellules de pose θ</translation>
    </message>
    <message>
        <source>Number of heading cells (36 = 10° each, RatSLAM default).</source>
        <translation>Nombre de cellules de cap (36 = 10° chacune, valeur par défaut de RatSLAM).</translation>
    </message>
    <message>
        <source>Experience threshold (cells)</source>
        <translation>Seuil d&apos;expérience (cellules)</translation>
    </message>
    <message>
        <source>A new experience when the pose-cell estimate moves further than this from the current experience (x, y and θ cells combined). RatSLAM default: 2.</source>
        <translation>Une nouvelle expérience est créée lorsque l&apos;estimation des cellules de pose s&apos;éloigne de l&apos;expérience actuelle de plus que cette valeur (cellules x, y et θ combinées). Valeur par défaut de RatSLAM&#xa0;: 2.</translation>
    </message>
    <message>
        <source>Map correction</source>
        <translation>Correction de la carte</translation>
    </message>
    <message>
        <source>Share of each link&apos;s error corrected per relaxation pass of the experience map. RatSLAM default: 0.5.</source>
        <translation>Part de l&apos;erreur de chaque lien corrigée à chaque passe de relaxation de la carte d&apos;expériences. Valeur par défaut de RatSLAM&#xa0;: 0,5.</translation>
    </message>
    <message>
        <source>Relaxation passes</source>
        <translation>Passes de relaxation</translation>
    </message>
    <message>
        <source>Relaxation passes over all links after every change of the map. RatSLAM default: 10.</source>
        <translation>Passes de relaxation sur tous les liens après chaque modification de la carte. Valeur par défaut de RatSLAM&#xa0;: 10.</translation>
    </message>
</context>
<context>
    <name>lodestone::app::StatisticsPage</name>
    <message>
        <source>Field variation and coverage per site (paper, Tables VII–VIII)</source>
        <translation>Variation du champ et couverture par site (article, tableaux VII–VIII)</translation>
    </message>
    <message>
        <source>σ is the standard deviation of a component over all fingerprints of the site: the larger it is, the more the field changes from cell to cell and the easier cells are to tell apart. The paper measured σ X′/Y′/Z′ of 5.70/4.63/5.11 µT in a house, 5.49/5.52/4.65 in an apartment and 6.99/4.84/8.08 in a lab (Table VII), against 1.45/1.28/0.55 in a garden and 3.53/3.30/2.65 in a street (Table VIII).</source>
        <translation>σ est l&apos;écart type d&apos;une composante sur toutes les empreintes du site&#xa0;: plus il est grand, plus le champ varie d&apos;une cellule à l&apos;autre et plus les cellules sont faciles à distinguer. L&apos;article a mesuré des σ X′/Y′/Z′ de 5,70/4,63/5,11 µT dans une maison, 5,49/5,52/4,65 dans un appartement et 6,99/4,84/8,08 dans un laboratoire (tableau VII), contre 1,45/1,28/0,55 dans un jardin et 3,53/3,30/2,65 dans une rue (tableau VIII).</translation>
    </message>
</context>
<context>
    <name>lodestone::app::SurveyPage</name>
    <message>
        <source>%v / %m samples, %1 s left</source>
        <translation>%v / %m échantillons, %1 s restantes</translation>
    </message>
    <message>
        <source>%v / %m samples</source>
        <translation>%v / %m échantillons</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Capteur</translation>
    </message>
    <message>
        <source>Use the simulated sensor</source>
        <translation>Utiliser le capteur simulé</translation>
    </message>
    <message>
        <source>A sensor without hardware in the demo building&apos;s field; it moves to each cell you capture.</source>
        <translation>Un capteur sans matériel dans le champ du bâtiment de démonstration&#xa0;; il se déplace vers chaque cellule que vous acquérez.</translation>
    </message>
    <message>
        <source>Survey progress</source>
        <translation>Avancement du relevé</translation>
    </message>
    <message>
        <source>Re-capture</source>
        <translation>Réacquérir</translation>
    </message>
    <message>
        <source>Keep</source>
        <translation>Conserver</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Undone: %1</source>
        <translation>Annulé&#xa0;: %1</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Rétablir</translation>
    </message>
    <message>
        <source>Redone: %1</source>
        <translation>Rétabli&#xa0;: %1</translation>
    </message>
    <message>
        <source>A capture is running: wait for it or cancel it first.</source>
        <translation>Une acquisition est en cours&#xa0;: attendez sa fin ou annulez-la d&apos;abord.</translation>
    </message>
    <message>
        <source>No sensor. Connect one on the Sensor page, or use the simulated sensor.</source>
        <translation>Aucun capteur. Connectez-en un sur la page Capteur ou utilisez le capteur simulé.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1&#xa0;: %2</translation>
    </message>
    <message>
        <source>No captures yet</source>
        <translation>Aucune acquisition pour l&apos;instant</translation>
    </message>
    <message>
        <source>Not yet on disk: the first capture creates an autosave file.</source>
        <translation>Pas encore sur le disque&#xa0;: la première acquisition crée un fichier de sauvegarde automatique.</translation>
    </message>
    <message>
        <source>Every cell is saved as it completes, to the autosave file %1. Use File → Save As to name it.</source>
        <translation>Chaque cellule est enregistrée dès qu&apos;elle est terminée, dans le fichier de sauvegarde automatique %1. Utilisez Fichier → Enregistrer sous pour lui donner un nom.</translation>
    </message>
    <message>
        <source>Every cell is saved to %1 as it completes.</source>
        <translation>Chaque cellule est enregistrée dans %1 dès qu&apos;elle est terminée.</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>Acquisition</translation>
    </message>
    <message>
        <source> samples</source>
        <translation> échantillons</translation>
    </message>
    <message>
        <source>Samples averaged per cell (the paper uses 200).</source>
        <translation>Échantillons moyennés par cellule (l&apos;article en utilise 200).</translation>
    </message>
    <message>
        <source>Per cell:</source>
        <translation>Par cellule&#xa0;:</translation>
    </message>
    <message>
        <source> µT</source>
        <translation> µT</translation>
    </message>
    <message>
        <source>A capture whose standard deviation exceeds this on any component is flagged as unstable.</source>
        <translation>Une acquisition dont l&apos;écart type dépasse cette valeur sur une composante est signalée comme instable.</translation>
    </message>
    <message>
        <source>Stability limit (sd):</source>
        <translation>Limite de stabilité (écart type)&#xa0;:</translation>
    </message>
    <message>
        <source>Hold the sensor still</source>
        <translation>Tenez le capteur immobile</translation>
    </message>
    <message>
        <source>Cancel capture</source>
        <translation>Annuler l&apos;acquisition</translation>
    </message>
    <message>
        <source>Click an empty cell on the plan to capture it; click a captured one to select it.</source>
        <translation>Cliquez sur une cellule vide du plan pour l&apos;acquérir&#xa0;; cliquez sur une cellule acquise pour la sélectionner.</translation>
    </message>
    <message>
        <source>Selected cell</source>
        <translation>Cellule sélectionnée</translation>
    </message>
    <message>
        <source>Note for this cell (e.g. “next to the radiator”)</source>
        <translation>Note pour cette cellule (p. ex. «&#xa0;à côté du radiateur&#xa0;»)</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Supprimer</translation>
    </message>
    <message>
        <source>No cell selected.</source>
        <translation>Aucune cellule sélectionnée.</translation>
    </message>
    <message>
        <source>Cell at (%1, %2) m</source>
        <translation>Cellule en (%1, %2) m</translation>
    </message>
    <message>
        <source>
F %1 µT (sd %2)
X&apos; %3, Y&apos; %4, Z&apos; %5 µT
%6 samples, largest sd %7 µT%8
%9, %10</source>
        <translation>
F %1 µT (é.t. %2)
X&apos; %3, Y&apos; %4, Z&apos; %5 µT
%6 échantillons, plus grand é.t. %7 µT%8
%9, %10</translation>
    </message>
    <message>
        <source> — unstable</source>
        <translation> — instable</translation>
    </message>
    <message>
        <source>
Capturing…</source>
        <translation>
Acquisition…</translation>
    </message>
    <message>
        <source>
Not captured yet.</source>
        <translation>
Pas encore acquise.</translation>
    </message>
    <message>
        <source>Walk mode</source>
        <translation>Mode parcours</translation>
    </message>
    <message>
        <source>Start walk</source>
        <translation>Démarrer le parcours</translation>
    </message>
    <message>
        <source>Finish</source>
        <translation>Terminer</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Bin walks into cells</source>
        <translation>Répartir les parcours en cellules</translation>
    </message>
    <message>
        <source>Average the walks&apos; samples per grid cell into fingerprints for the cells not captured yet.</source>
        <translation>Moyenner les échantillons des parcours par cellule de la grille en empreintes, pour les cellules pas encore acquises.</translation>
    </message>
    <message>
        <source>Recording: %1 samples, %2 waypoints. Click the plan where you are as you pass landmarks.</source>
        <translation>Enregistrement&#xa0;: %1 échantillons, %2 points de passage. Cliquez sur le plan à l&apos;endroit où vous êtes en passant des repères.</translation>
    </message>
    <message numerus="yes">
        <source>%n walk(s) stored for this site.</source>
        <translation>
            <numerusform>%n parcours enregistré pour ce site.</numerusform>
            <numerusform>%n parcours enregistrés pour ce site.</numerusform>
        </translation>
    </message>
    <message>
        <source>Map confidence</source>
        <translation>Confiance de la carte</translation>
    </message>
    <message>
        <source>From the Gaussian-process map of F: the share of the walkable cells where the map&apos;s
predicted sd is at or below the target, and the cells that would help it most.</source>
        <translation>D&apos;après la carte de F par processus gaussien&#xa0;: la part des cellules accessibles où l&apos;écart-type
prédit de la carte est au plus la cible, et les cellules qui l&apos;aideraient le plus.</translation>
    </message>
    <message>
        <source>How well the map must know the field (predicted sd) for a cell to count as known</source>
        <translation>Avec quelle précision la carte doit connaître le champ (écart-type prédit) pour qu&apos;une cellule compte comme connue</translation>
    </message>
    <message>
        <source>Show next cells</source>
        <translation>Montrer les cellules suivantes</translation>
    </message>
    <message>
        <source>Ring the cells where a capture would reduce the map&apos;s uncertainty most,
numbered best first and at least 1 m apart; follow them or not</source>
        <translation>Entourer les cellules où une mesure réduirait le plus l&apos;incertitude de la carte,
numérotées de la meilleure à la moins bonne et espacées d&apos;au moins 1 m&#xa0;; à suivre ou non</translation>
    </message>
    <message>
        <source>Target sd:</source>
        <translation>Écart-type cible&#xa0;:</translation>
    </message>
    <message>
        <source>%1 (x %2, y %3 m)</source>
        <translation>%1 (x %2, y %3 m)</translation>
    </message>
    <message>
        <source>cell</source>
        <translation>cellule</translation>
    </message>
    <message>
        <source>%1. %2, sd %3 %4</source>
        <translation>%1. %2, écart-type %3 %4</translation>
    </message>
    <message>
        <source>%1. %2</source>
        <translation>%1. %2</translation>
    </message>
    <message>
        <source>Next cells to measure:
%1</source>
        <translation>Prochaines cellules à mesurer&#xa0;:
%1</translation>
    </message>
</context>
<context>
    <name>lodestone::core</name>
    <message>
        <source>gaps %1 % &gt;= %2 %</source>
        <translation>lacunes %1 % &gt;= %2 %</translation>
    </message>
    <message>
        <source>variance %1 % &gt;= %2 %</source>
        <translation>variance %1 % &gt;= %2 %</translation>
    </message>
    <message>
        <source>wobble %1 % &gt;= %2 %</source>
        <translation>oscillation %1 % &gt;= %2 %</translation>
    </message>
    <message>
        <source>fit error %1 % &gt;= %2 %</source>
        <translation>erreur d&apos;ajustement %1 % &gt;= %2 %</translation>
    </message>
    <message>
        <source>field %1 uT outside the accepted geomagnetic range</source>
        <translation>champ %1 µT hors de la plage géomagnétique acceptée</translation>
    </message>
    <message>
        <source>field %1 uT is %2 % from the expected %3 uT</source>
        <translation>champ %1 µT à %2 % des %3 µT attendus</translation>
    </message>
    <message>
        <source>requested: circle fit in the %1 plane (rotation about %2&apos;)</source>
        <translation>demandé&#xa0;: ajustement de cercle dans le plan %1 (rotation autour de %2&apos;)</translation>
    </message>
    <message>
        <source>requested: %1 (%2-parameter fit)</source>
        <translation>demandé&#xa0;: %1 (ajustement à %2 paramètres)</translation>
    </message>
    <message>
        <source>auto: the samples lie in a plane (thickness %1 &lt; %2): a planar rotation about %3&apos;, circle fit in the %4 plane; the %3&apos; offset is not observable</source>
        <translation>auto&#xa0;: les échantillons sont dans un plan (épaisseur %1 &lt; %2)&#xa0;: rotation plane autour de %3&apos;, ajustement de cercle dans le plan %4&#xa0;; le décalage %3&apos; n&apos;est pas observable</translation>
    </message>
    <message>
        <source>auto: sphere (hard iron only)</source>
        <translation>auto&#xa0;: sphère (fer dur seulement)</translation>
    </message>
    <message>
        <source>auto: %1: fit error %2 % against %3 % for the %4 (%5 samples, gaps %6 %)</source>
        <translation>auto&#xa0;: %1&#xa0;: erreur d&apos;ajustement %2 % contre %3 % pour %4 (%5 échantillons, lacunes %6 %)</translation>
    </message>
    <message>
        <source>auto: sphere (hard iron only); the ellipsoids did not improve the fit by the margin</source>
        <translation>auto&#xa0;: sphère (fer dur seulement)&#xa0;; les ellipsoïdes n&apos;ont pas assez amélioré l&apos;ajustement</translation>
    </message>
    <message>
        <source>auto: sphere (hard iron only); %1</source>
        <translation>auto&#xa0;: sphère (fer dur seulement)&#xa0;; %1</translation>
    </message>
    <message>
        <source>the database has no rooms</source>
        <translation>la base de données n&apos;a pas de pièces</translation>
    </message>
</context>
<context>
    <name>lodestone::models</name>
    <message>
        <source>the device is held at the survey&apos;s orientation</source>
        <translation>l&apos;appareil est tenu dans l&apos;orientation du relevé</translation>
    </message>
    <message>
        <source>Orientation fixed: %1, so the sensor axes point as they did during the survey.</source>
        <translation>Orientation fixe&#xa0;: %1, de sorte que les axes du capteur pointent comme pendant le relevé.</translation>
    </message>
    <message>
        <source>Waiting for the first sample to show whether the sensor reports gravity.</source>
        <translation>En attente du premier échantillon pour savoir si le capteur fournit la gravité.</translation>
    </message>
    <message>
        <source>The sensor reports gravity, so the tilt-compensated horizontal and vertical components do not depend on how it is held.</source>
        <translation>Le capteur fournit la gravité&#xa0;: les composantes horizontale et verticale compensées en inclinaison ne dépendent donc pas de la façon dont il est tenu.</translation>
    </message>
    <message>
        <source>The sensor reports gravity, but the database was surveyed without it (it has no tilt-compensated H, Z), so only the total intensity is comparable.</source>
        <translation>Le capteur fournit la gravité, mais la base de données a été relevée sans elle (elle n&apos;a pas de H, Z compensés en inclinaison)&#xa0;: seule l&apos;intensité totale est donc comparable.</translation>
    </message>
    <message>
        <source>The sensor reports no gravity, and only the total intensity does not depend on the device&apos;s orientation.</source>
        <translation>Le capteur ne fournit pas la gravité, et seule l&apos;intensité totale ne dépend pas de l&apos;orientation de l&apos;appareil.</translation>
    </message>
    <message>
        <source>total intensity |B|, independent of how the device is held</source>
        <translation>intensité totale |B|, indépendante de la façon dont l&apos;appareil est tenu</translation>
    </message>
    <message>
        <source>sensor x axis (depends on heading)</source>
        <translation>axe x du capteur (dépend du cap)</translation>
    </message>
    <message>
        <source>sensor y axis (depends on heading)</source>
        <translation>axe y du capteur (dépend du cap)</translation>
    </message>
    <message>
        <source>sensor z axis (vertical when the device is held level)</source>
        <translation>axe z du capteur (vertical lorsque l&apos;appareil est tenu à plat)</translation>
    </message>
    <message>
        <source>sensor-frame horizontal sqrt(X&apos;² + Y&apos;²), heading-invariant when level</source>
        <translation>horizontale dans le repère du capteur sqrt(X&apos;² + Y&apos;²), indépendante du cap à plat</translation>
    </message>
    <message>
        <source>tilt-compensated vertical component (needs gravity)</source>
        <translation>composante verticale compensée en inclinaison (nécessite la gravité)</translation>
    </message>
    <message>
        <source>tilt-compensated horizontal component (needs gravity)</source>
        <translation>composante horizontale compensée en inclinaison (nécessite la gravité)</translation>
    </message>
    <message>
        <source>The walk &apos;%1&apos; has fewer than two samples.</source>
        <translation>Le parcours «&#xa0;%1&#xa0;» a moins de deux échantillons.</translation>
    </message>
    <message>
        <source>Odometry from ground truth needs a position for every sample; &apos;%1&apos; has none or a gap.</source>
        <translation>L&apos;odométrie issue de la vérité terrain nécessite une position pour chaque échantillon&#xa0;; «&#xa0;%1&#xa0;» n&apos;en a aucune ou présente une lacune.</translation>
    </message>
    <message>
        <source>Wheel odometry reads the v and w columns of a walk CSV; open the walk from its CSV file.</source>
        <translation>L&apos;odométrie des roues lit les colonnes v et w d&apos;un CSV de parcours&#xa0;; ouvrez le parcours depuis son fichier CSV.</translation>
    </message>
    <message>
        <source>No odometry for &apos;%1&apos;: %2</source>
        <translation>Aucune odométrie pour «&#xa0;%1&#xa0;»&#xa0;: %2</translation>
    </message>
    <message>
        <source>Cannot read the walk %1: %2</source>
        <translation>Impossible de lire le parcours %1&#xa0;: %2</translation>
    </message>
</context>
<context>
    <name>lodestone::models::CalibrationStore</name>
    <message>
        <source>The calibration could not be stored in the project.</source>
        <translation>L&apos;étalonnage n&apos;a pas pu être enregistré dans le projet.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::CalibrationUploader</name>
    <message>
        <source>This sensor does not report its calibration back (it is no MotionCal-firmware device), so a calibration sent to it could not be confirmed.</source>
        <translation>Ce capteur ne renvoie pas son étalonnage (ce n&apos;est pas un appareil à micrologiciel MotionCal)&#xa0;: un étalonnage qui lui serait envoyé ne pourrait donc pas être confirmé.</translation>
    </message>
    <message>
        <source>The calibration cannot be sent: %1</source>
        <translation>L&apos;étalonnage ne peut pas être envoyé&#xa0;: %1</translation>
    </message>
    <message>
        <source>The calibration could not be written to %1 (is it connected?).</source>
        <translation>L&apos;étalonnage n&apos;a pas pu être écrit sur %1 (est-il connecté&#xa0;?).</translation>
    </message>
    <message>
        <source>Sent %1 bytes; waiting for the device to echo its new calibration…</source>
        <translation>%1 octets envoyés&#xa0;; en attente du renvoi du nouvel étalonnage par l&apos;appareil…</translation>
    </message>
    <message>
        <source>Sending cancelled.</source>
        <translation>Envoi annulé.</translation>
    </message>
    <message>
        <source>The device confirmed the calibration (its Cal1 and Cal2 echo match what was sent).</source>
        <translation>L&apos;appareil a confirmé l&apos;étalonnage (ses renvois Cal1 et Cal2 correspondent à ce qui a été envoyé).</translation>
    </message>
    <message>
        <source>offsets (Cal1)</source>
        <translation>décalages (Cal1)</translation>
    </message>
    <message>
        <source> and </source>
        <translation> et </translation>
    </message>
    <message>
        <source>soft-iron matrix (Cal2)</source>
        <translation>matrice de fer doux (Cal2)</translation>
    </message>
    <message>
        <source>The device echoed a different calibration: its %1 do not match what was sent. The device may not have stored it; send again.</source>
        <translation>L&apos;appareil a renvoyé un étalonnage différent (écart sur&#xa0;: %1). Il ne l&apos;a peut-être pas enregistré&#xa0;; renvoyez-le.</translation>
    </message>
    <message>
        <source>No calibration echo from the device within %1 s; it may not have stored the calibration.</source>
        <translation>Aucun renvoi d&apos;étalonnage par l&apos;appareil dans un délai de %1 s&#xa0;; il n&apos;a peut-être pas enregistré l&apos;étalonnage.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::CalibrationWizard</name>
    <message>
        <source>The sensor changed, so the calibration was restarted.</source>
        <translation>Le capteur a changé&#xa0;: l&apos;étalonnage a été recommencé.</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Connexion</translation>
    </message>
    <message>
        <source>Live check</source>
        <translation>Contrôle en direct</translation>
    </message>
    <message>
        <source>Rotate</source>
        <translation>Rotation</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Vérification</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Enregistrement</translation>
    </message>
    <message>
        <source>Waiting for samples from the sensor…</source>
        <translation>En attente d&apos;échantillons du capteur…</translation>
    </message>
    <message>
        <source>Uncalibrated |B| = %1 µT, within the Earth&apos;s field range (%2–%3 µT).</source>
        <translation>|B| non étalonné = %1 µT, dans la plage du champ terrestre (%2–%3 µT).</translation>
    </message>
    <message>
        <source>Uncalibrated |B| = %1 µT is outside the Earth&apos;s field range (%2–%3 µT): check the sensor&apos;s unit and scale, and keep it away from magnets, steel and electronics.</source>
        <translation>|B| non étalonné = %1 µT est hors de la plage du champ terrestre (%2–%3 µT)&#xa0;: vérifiez l&apos;unité et l&apos;échelle du capteur, et tenez-le éloigné des aimants, de l&apos;acier et de l&apos;électronique.</translation>
    </message>
    <message>
        <source>Connect a sensor on the Sensor page first.</source>
        <translation>Connectez d&apos;abord un capteur sur la page Capteur.</translation>
    </message>
    <message>
        <source>No calibration can be made from these samples yet: %1</source>
        <translation>Aucun étalonnage ne peut encore être calculé à partir de ces échantillons&#xa0;: %1</translation>
    </message>
    <message>
        <source>the metrics have not yet been good together</source>
        <translation>les indicateurs n&apos;ont pas encore été bons simultanément</translation>
    </message>
    <message>
        <source>This calibration is not acceptable yet: %1.</source>
        <translation>Cet étalonnage n&apos;est pas encore acceptable&#xa0;: %1.</translation>
    </message>
    <message>
        <source>; </source>
        <translation>&#xa0;; </translation>
    </message>
    <message>
        <source>There is no calibration to save.</source>
        <translation>Il n&apos;y a aucun étalonnage à enregistrer.</translation>
    </message>
    <message>
        <source>Only an acceptable calibration can be sent to the device.</source>
        <translation>Seul un étalonnage acceptable peut être envoyé à l&apos;appareil.</translation>
    </message>
    <message>
        <source>Press Start to read the sensor&apos;s field.</source>
        <translation>Cliquez sur Démarrer pour lire le champ du capteur.</translation>
    </message>
    <message>
        <source>Connect a sensor on the Sensor page, then press Start.</source>
        <translation>Connectez un capteur sur la page Capteur, puis cliquez sur Démarrer.</translation>
    </message>
    <message>
        <source>Hold the sensor still while its field is read.</source>
        <translation>Tenez le capteur immobile pendant la lecture de son champ.</translation>
    </message>
    <message>
        <source>The field reads well. Press Rotate and turn the sensor slowly through every orientation.</source>
        <translation>Le champ est correct. Cliquez sur Rotation et tournez lentement le capteur dans toutes les orientations.</translation>
    </message>
    <message>
        <source>Enough samples: press Review.</source>
        <translation>Assez d&apos;échantillons&#xa0;: cliquez sur Vérification.</translation>
    </message>
    <message>
        <source>Coverage and fit are good: press Review.</source>
        <translation>La couverture et l&apos;ajustement sont bons&#xa0;: cliquez sur Vérification.</translation>
    </message>
    <message>
        <source>Too fast: hold still a moment, then turn the sensor slowly and smoothly.</source>
        <translation>Trop rapide&#xa0;: restez immobile un instant, puis tournez le capteur lentement et régulièrement.</translation>
    </message>
    <message>
        <source>Rotate the sensor: tumble it slowly through every orientation (or one full turn flat on a table).</source>
        <translation>Tournez le capteur&#xa0;: faites-le basculer lentement dans toutes les orientations (ou un tour complet à plat sur une table).</translation>
    </message>
    <message>
        <source>Keep rotating: %1 of %2 regions still empty.</source>
        <translation>Continuez la rotation&#xa0;: %1 régions sur %2 encore vides.</translation>
    </message>
    <message>
        <source>Keep rotating: %1 samples so far.</source>
        <translation>Continuez la rotation&#xa0;: %1 échantillons jusqu&apos;ici.</translation>
    </message>
    <message>
        <source>Check the circles, then Save.</source>
        <translation>Vérifiez les cercles, puis enregistrez.</translation>
    </message>
    <message>
        <source>Not acceptable yet: go back and rotate more.</source>
        <translation>Pas encore acceptable&#xa0;: revenez en arrière et tournez davantage.</translation>
    </message>
    <message>
        <source>Saved. Later samples of this sensor are corrected.</source>
        <translation>Enregistré. Les échantillons suivants de ce capteur sont corrigés.</translation>
    </message>
    <message>
        <source>Gaps</source>
        <translation>Lacunes</translation>
    </message>
    <message>
        <source>Variance</source>
        <translation>Variance</translation>
    </message>
    <message>
        <source>Wobble</source>
        <translation>Oscillation</translation>
    </message>
    <message>
        <source>Fit error</source>
        <translation>Erreur d&apos;ajustement</translation>
    </message>
</context>
<context>
    <name>lodestone::models::CaptureSession</name>
    <message>
        <source>The sensor stopped sending samples.</source>
        <translation>Le capteur a cessé d&apos;envoyer des échantillons.</translation>
    </message>
    <message>
        <source>The sensor was replaced.</source>
        <translation>Le capteur a été remplacé.</translation>
    </message>
    <message>
        <source>A capture is already running.</source>
        <translation>Une acquisition est déjà en cours.</translation>
    </message>
    <message>
        <source>No sensor is streaming: connect one on the Sensor page.</source>
        <translation>Aucun capteur n&apos;émet de flux&#xa0;: connectez-en un sur la page Capteur.</translation>
    </message>
    <message>
        <source>A capture needs at least one sample.</source>
        <translation>Une acquisition nécessite au moins un échantillon.</translation>
    </message>
    <message>
        <source>The sensor reported an error.</source>
        <translation>Le capteur a signalé une erreur.</translation>
    </message>
    <message>
        <source>The sensor disconnected.</source>
        <translation>Le capteur s&apos;est déconnecté.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::DiagnosticsInterferenceModel</name>
    <message>
        <source>The sensor was changed; the interference test stopped.</source>
        <translation>Le capteur a changé&#xa0;; le test d&apos;interférence s&apos;est arrêté.</translation>
    </message>
    <message>
        <source>ongoing</source>
        <translation>en cours</translation>
    </message>
    <message>
        <source>#</source>
        <translation>n°</translation>
    </message>
    <message>
        <source>Start (s)</source>
        <translation>Début (s)</translation>
    </message>
    <message>
        <source>End (s)</source>
        <translation>Fin (s)</translation>
    </message>
    <message>
        <source>Duration (s)</source>
        <translation>Durée (s)</translation>
    </message>
    <message>
        <source>Peak deviation (%1)</source>
        <translation>Écart maximal (%1)</translation>
    </message>
    <message>
        <source>ΔF at peak (%1)</source>
        <translation>ΔF au maximum (%1)</translation>
    </message>
    <message>
        <source>Invalid interference test settings: %1.</source>
        <translation>Paramètres du test d&apos;interférence invalides&#xa0;: %1.</translation>
    </message>
    <message>
        <source>Connect a sensor first: the interference test reads the streaming sensor.</source>
        <translation>Connectez d&apos;abord un capteur&#xa0;: le test d&apos;interférence lit le capteur qui émet le flux.</translation>
    </message>
    <message>
        <source>There is no interference test to save yet.</source>
        <translation>Il n&apos;y a encore aucun test d&apos;interférence à enregistrer.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::DiagnosticsStaticTestModel</name>
    <message>
        <source>The sensor was changed during the static test; the test was stopped after %1 samples.</source>
        <translation>Le capteur a changé pendant le test statique&#xa0;; le test a été arrêté après %1 échantillons.</translation>
    </message>
    <message>
        <source>The sensor failed during the static test; the test was stopped after %1 samples.</source>
        <translation>Le capteur a rencontré une erreur pendant le test statique&#xa0;; le test a été arrêté après %1 échantillons.</translation>
    </message>
    <message>
        <source>%1 standard errors: above about 3 the shift is more than sensor noise.</source>
        <translation>%1 erreurs types&#xa0;: au-delà d&apos;environ 3, la variation dépasse le bruit du capteur.</translation>
    </message>
    <message>
        <source>As the paper&apos;s Table V: reference ÷ this run × 100 %; 100 % means equal.</source>
        <translation>Comme le tableau V de l&apos;article&#xa0;: référence ÷ cet essai × 100 %&#xa0;; 100 % signifie égal.</translation>
    </message>
    <message>
        <source>Component</source>
        <translation>Composante</translation>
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
        <translation>μ réf. (%1)</translation>
    </message>
    <message>
        <source>Ref. σ (%1)</source>
        <translation>σ réf. (%1)</translation>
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
        <translation>Variation (%1)</translation>
    </message>
    <message>
        <source>A static test needs at least 2 samples.</source>
        <translation>Un test statique nécessite au moins 2 échantillons.</translation>
    </message>
    <message>
        <source>Connect a sensor first: the static test reads the streaming sensor.</source>
        <translation>Connectez d&apos;abord un capteur&#xa0;: le test statique lit le capteur qui émet le flux.</translation>
    </message>
    <message>
        <source>Static test cancelled after %1 samples.</source>
        <translation>Test statique annulé après %1 échantillons.</translation>
    </message>
    <message>
        <source>previous run</source>
        <translation>essai précédent</translation>
    </message>
    <message>
        <source>There is no static test result to save yet.</source>
        <translation>Il n&apos;y a encore aucun résultat de test statique à enregistrer.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::EvaluationModel</name>
    <message>
        <source>With the room known every estimate is restricted to the true room.</source>
        <translation>Avec la pièce connue, chaque estimation est restreinte à la pièce réelle.</translation>
    </message>
    <message numerus="yes">
        <source>%n test position(s)</source>
        <translation>
            <numerusform>%n position de test</numerusform>
            <numerusform>%n positions de test</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n component(s) in the measurement model</source>
        <translation>
            <numerusform>%n composante dans le modèle de mesure</numerusform>
            <numerusform>%n composantes dans le modèle de mesure</numerusform>
        </translation>
    </message>
    <message>
        <source>Mean [m]</source>
        <translation>Moyenne [m]</translation>
    </message>
    <message>
        <source>Median [m]</source>
        <translation>Médiane [m]</translation>
    </message>
    <message>
        <source>90th percentile [m]</source>
        <translation>90e centile [m]</translation>
    </message>
    <message>
        <source>Min [m]</source>
        <translation>Min [m]</translation>
    </message>
    <message>
        <source>Max [m]</source>
        <translation>Max [m]</translation>
    </message>
    <message>
        <source>Within 1 m [%]</source>
        <translation>À moins de 1 m [%]</translation>
    </message>
    <message>
        <source>Room correct [%]</source>
        <translation>Pièce correcte [%]</translation>
    </message>
    <message>
        <source>No site is open.</source>
        <translation>Aucun site n&apos;est ouvert.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1&#xa0;: %2</translation>
    </message>
    <message>
        <source>N/A</source>
        <translation>N/D</translation>
    </message>
</context>
<context>
    <name>lodestone::models::FieldStatisticsModel</name>
    <message>
        <source>sample standard deviation over the fingerprints (Tables VII-VIII)</source>
        <translation>écart type d&apos;échantillon sur les empreintes (tableaux VII-VIII)</translation>
    </message>
    <message>
        <source>fingerprints with a value of this component</source>
        <translation>empreintes ayant une valeur pour cette composante</translation>
    </message>
    <message>
        <source>Std [%1]</source>
        <translation>Écart type [%1]</translation>
    </message>
    <message>
        <source>Mean [%1]</source>
        <translation>Moyenne [%1]</translation>
    </message>
    <message>
        <source>Min [%1]</source>
        <translation>Min [%1]</translation>
    </message>
    <message>
        <source>Max [%1]</source>
        <translation>Max [%1]</translation>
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
            <numerusform>%n échantillon de %1</numerusform>
            <numerusform>%n échantillons de %1</numerusform>
        </translation>
    </message>
    <message>
        <source>standard deviation of F over the samples of the cell</source>
        <translation>écart type de F sur les échantillons de la cellule</translation>
    </message>
    <message>
        <source>number of samples averaged</source>
        <translation>nombre d&apos;échantillons moyennés</translation>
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
        <translation>Pièce</translation>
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
        <translation>Aucun site n&apos;est ouvert.</translation>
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
        <translation>Aucun site n&apos;est ouvert.</translation>
    </message>
    <message>
        <source>No fingerprint of this site has %1.</source>
        <translation>Aucune empreinte de ce site n&apos;a de valeur pour %1.</translation>
    </message>
    <message>
        <source>No grid cell was measured in both surveys.</source>
        <translation>Aucune cellule de la grille n&apos;a été mesurée dans les deux relevés.</translation>
    </message>
    <message>
        <source>sd of %1 [%2]</source>
        <translation>écart-type de %1 [%2]</translation>
    </message>
    <message>
        <source>No Gaussian-process map: %1</source>
        <translation>Pas de carte par processus gaussien&#xa0;: %1</translation>
    </message>
</context>
<context>
    <name>lodestone::models::IoError</name>
    <message>
        <source>The file was not found.</source>
        <translation>Le fichier est introuvable.</translation>
    </message>
    <message>
        <source>This is not a Lodestone file.</source>
        <translation>Ce n&apos;est pas un fichier Lodestone.</translation>
    </message>
    <message>
        <source>The file was written by a newer Lodestone; update Lodestone to open it.</source>
        <translation>Le fichier a été écrit par une version plus récente de Lodestone&#xa0;; mettez Lodestone à jour pour l&apos;ouvrir.</translation>
    </message>
    <message>
        <source>The file is damaged; it was left as it is.</source>
        <translation>Le fichier est endommagé&#xa0;; il a été laissé tel quel.</translation>
    </message>
    <message>
        <source>The file&apos;s content is not in the expected format.</source>
        <translation>Le contenu du fichier n&apos;est pas au format attendu.</translation>
    </message>
    <message>
        <source>The file could not be written.</source>
        <translation>Le fichier n&apos;a pas pu être écrit.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::LiveLocalizationModel</name>
    <message>
        <source>Off the map: for %1 s or longer, even the best-matching fingerprint differs from the reading by more than %2 σ in at least one of the compared components. A correct map explains a reading within 4 σ with probability 99.99 %; beyond it the device is outside the surveyed area, the sensor is not calibrated, or the room changed.</source>
        <translation>Hors carte&#xa0;: depuis %1 s ou plus, même l&apos;empreinte qui correspond le mieux diffère de la mesure de plus de %2 σ sur au moins une des composantes comparées. Une carte correcte explique une mesure à 4 σ près avec une probabilité de 99,99 %&#xa0;; au-delà, l&apos;appareil est hors de la zone relevée, le capteur n&apos;est pas étalonné ou la pièce a changé.</translation>
    </message>
    <message>
        <source>Chosen by hand; automatic would compare %1. %2</source>
        <translation>Choisi manuellement&#xa0;; le mode automatique comparerait %1. %2</translation>
    </message>
    <message>
        <source>The site has no fingerprints to localize against.</source>
        <translation>Le site n&apos;a aucune empreinte par rapport à laquelle localiser.</translation>
    </message>
    <message>
        <source>Sample not localized: %1.</source>
        <translation>Échantillon non localisé&#xa0;: %1.</translation>
    </message>
    <message>
        <source>Outside the map&apos;s band: for %1 s or longer, the reading&apos;s F differs from the Gaussian-process map at the best match by more than %2 times the sd the map expects of a reading there. The map predicts a reading within 3 sd with probability 99.7 %; beyond it the field has changed since the survey (moved furniture, new steel) or the sensor has an offset.</source>
        <translation>Hors de la bande de la carte&#xa0;: pendant %1 s ou plus, le F de la mesure s&apos;écarte de la carte par processus gaussien, au meilleur appariement, de plus de %2 fois l&apos;écart-type que la carte attend d&apos;une mesure à cet endroit. La carte prédit une mesure à moins de 3 écarts-types avec une probabilité de 99,7 %&#xa0;; au-delà, le champ a changé depuis le relevé (meubles déplacés, nouvel acier) ou le capteur a un décalage.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::PlanEditor</name>
    <message>
        <source>Floor plans (*.png *.jpg *.jpeg *.pdf);;All files (*)</source>
        <translation>Plans d&apos;étage (*.png *.jpg *.jpeg *.pdf);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Floor plans (*.png *.jpg *.jpeg);;All files (*)</source>
        <translation>Plans d&apos;étage (*.png *.jpg *.jpeg);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>No site is open.</source>
        <translation>Aucun site n&apos;est ouvert.</translation>
    </message>
    <message>
        <source>The change could not be recorded.</source>
        <translation>La modification n&apos;a pas pu être enregistrée.</translation>
    </message>
    <message>
        <source>%1: not a readable PDF file.</source>
        <translation>%1&#xa0;: fichier PDF illisible.</translation>
    </message>
    <message numerus="yes">
        <source>%1 has %n page(s); page %2 does not exist.</source>
        <translation>
            <numerusform>%1 a %n page&#xa0;; la page %2 n&apos;existe pas.</numerusform>
            <numerusform>%1 a %n pages&#xa0;; la page %2 n&apos;existe pas.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: page %2 could not be rendered.</source>
        <translation>%1&#xa0;: la page %2 n&apos;a pas pu être rendue.</translation>
    </message>
    <message>
        <source>This build of Lodestone cannot read PDF files (it was built without Qt PDF, Debian package qt6-pdf-dev). Export the page as PNG and import that.</source>
        <translation>Cette version de Lodestone ne peut pas lire les fichiers PDF (elle a été compilée sans Qt PDF, paquet Debian qt6-pdf-dev). Exportez la page en PNG et importez celle-ci.</translation>
    </message>
    <message>
        <source>%1: cannot be read (%2).</source>
        <translation>%1&#xa0;: lecture impossible (%2).</translation>
    </message>
    <message>
        <source>%1: not a PNG or JPEG image Lodestone can read.</source>
        <translation>%1&#xa0;: ce n&apos;est pas une image PNG ou JPEG lisible par Lodestone.</translation>
    </message>
    <message>
        <source>Import floor plan %1</source>
        <translation>Import du plan d&apos;étage %1</translation>
    </message>
    <message>
        <source>Set plan scale to %1 m/px</source>
        <translation>Échelle du plan à %1 m/px</translation>
    </message>
    <message>
        <source>The new scale could not be recorded.</source>
        <translation>La nouvelle échelle n&apos;a pas pu être enregistrée.</translation>
    </message>
    <message>
        <source>The origin must be a point on the plan.</source>
        <translation>L&apos;origine doit être un point du plan.</translation>
    </message>
    <message>
        <source>Move the site origin</source>
        <translation>Déplacement de l&apos;origine du site</translation>
    </message>
    <message>
        <source>The new origin could not be recorded.</source>
        <translation>La nouvelle origine n&apos;a pas pu être enregistrée.</translation>
    </message>
    <message>
        <source>The grid cell must be between 0.1 m and 10 m.</source>
        <translation>La cellule de la grille doit mesurer entre 0,1 m et 10 m.</translation>
    </message>
    <message>
        <source>Set grid to %1 m</source>
        <translation>Grille à %1 m</translation>
    </message>
    <message>
        <source>Room %1</source>
        <translation>Pièce %1</translation>
    </message>
    <message>
        <source>There is already a room called %1.</source>
        <translation>Une pièce nommée %1 existe déjà.</translation>
    </message>
    <message>
        <source>A room needs at least three corners around a real area.</source>
        <translation>Une pièce nécessite au moins trois coins délimitant une surface réelle.</translation>
    </message>
    <message>
        <source>Add room %1</source>
        <translation>Ajout de la pièce %1</translation>
    </message>
    <message>
        <source>An obstacle needs an area (drag two opposite corners).</source>
        <translation>Un obstacle nécessite une surface (faites glisser entre deux coins opposés).</translation>
    </message>
    <message>
        <source>Mark obstacle</source>
        <translation>Marquage d&apos;un obstacle</translation>
    </message>
    <message>
        <source>Remove room %1</source>
        <translation>Suppression de la pièce %1</translation>
    </message>
    <message>
        <source>Remove obstacle</source>
        <translation>Suppression de l&apos;obstacle</translation>
    </message>
    <message>
        <source>Click a point away from the origin, in the direction the site&apos;s x axis should run.</source>
        <translation>Cliquez sur un point éloigné de l&apos;origine, dans la direction que doit suivre l&apos;axe x du site.</translation>
    </message>
    <message>
        <source>Turn the site x axis to %1°</source>
        <translation>Tourner l&apos;axe x du site à %1°</translation>
    </message>
    <message>
        <source>The new axis direction could not be recorded.</source>
        <translation>La nouvelle direction de l&apos;axe n&apos;a pas pu être enregistrée.</translation>
    </message>
    <message>
        <source>The latitude must be between -89° and 89°.</source>
        <translation>La latitude doit être comprise entre -89° et 89°.</translation>
    </message>
    <message>
        <source>The longitude must be between -180° and 180°.</source>
        <translation>La longitude doit être comprise entre -180° et 180°.</translation>
    </message>
    <message>
        <source>The bearing must be a number of degrees.</source>
        <translation>L&apos;azimut doit être un nombre de degrés.</translation>
    </message>
    <message>
        <source>Set geo-reference</source>
        <translation>Définir la géoréférence</translation>
    </message>
    <message>
        <source>Remove geo-reference</source>
        <translation>Supprimer la géoréférence</translation>
    </message>
</context>
<context>
    <name>lodestone::models::ProjectModel</name>
    <message>
        <source>%1: could not be read (%2).</source>
        <translation>%1&#xa0;: lecture impossible (%2).</translation>
    </message>
    <message>
        <source>%1: could not be written (%2).</source>
        <translation>%1&#xa0;: écriture impossible (%2).</translation>
    </message>
    <message>
        <source>Cannot create the autosave folder %1: nothing was recorded.</source>
        <translation>Impossible de créer le dossier de sauvegarde automatique %1&#xa0;: rien n&apos;a été enregistré.</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Sans titre</translation>
    </message>
    <message>
        <source>Cannot write the project file (%1): nothing was recorded.</source>
        <translation>Impossible d&apos;écrire le fichier de projet (%1)&#xa0;: rien n&apos;a été enregistré.</translation>
    </message>
    <message>
        <source>The change was not recorded: %1</source>
        <translation>La modification n&apos;a pas été enregistrée&#xa0;: %1</translation>
    </message>
    <message>
        <source>The fingerprint to delete is no longer in the project.</source>
        <translation>L&apos;empreinte à supprimer n&apos;est plus dans le projet.</translation>
    </message>
    <message>
        <source>The fingerprint to change is no longer in the project.</source>
        <translation>L&apos;empreinte à modifier n&apos;est plus dans le projet.</translation>
    </message>
    <message>
        <source>The walk to delete is no longer in the project.</source>
        <translation>Le parcours à supprimer n&apos;est plus dans le projet.</translation>
    </message>
    <message>
        <source>The calibration was not recorded: %1</source>
        <translation>L&apos;étalonnage n&apos;a pas été enregistré&#xa0;: %1</translation>
    </message>
    <message>
        <source>The new plan frame was not recorded (the old one is kept): %1</source>
        <translation>Le nouveau repère du plan n&apos;a pas été enregistré (l&apos;ancien est conservé)&#xa0;: %1</translation>
    </message>
    <message>
        <source>A floor needs a name.</source>
        <translation>Un étage doit avoir un nom.</translation>
    </message>
    <message>
        <source>There is already a floor called “%1”; choose another name.</source>
        <translation>Il existe déjà un étage nommé «&#xa0;%1&#xa0;»&#xa0;; choisissez un autre nom.</translation>
    </message>
    <message>
        <source>The floor was not added: %1</source>
        <translation>L&apos;étage n&apos;a pas été ajouté&#xa0;: %1</translation>
    </message>
    <message>
        <source>The floor was not removed: %1</source>
        <translation>L&apos;étage n&apos;a pas été supprimé&#xa0;: %1</translation>
    </message>
    <message>
        <source>Add floor %1</source>
        <translation>Ajout de l&apos;étage %1</translation>
    </message>
    <message>
        <source>The floor could not be recorded in the project file.</source>
        <translation>L&apos;étage n&apos;a pas pu être enregistré dans le fichier de projet.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::ReportModel</name>
    <message>
        <source>No report: %1.</source>
        <translation>Aucun rapport&#xa0;: %1.</translation>
    </message>
    <message>
        <source>%1, route %2 (Table XI)</source>
        <translation>%1, itinéraire %2 (tableau XI)</translation>
    </message>
    <message>
        <source>%1, room known (Table X)</source>
        <translation>%1, pièce connue (tableau X)</translation>
    </message>
    <message>
        <source>%1, room unknown (Table IX)</source>
        <translation>%1, pièce inconnue (tableau IX)</translation>
    </message>
    <message>
        <source>%1, room known</source>
        <translation>%1, pièce connue</translation>
    </message>
    <message>
        <source>Build the report first.</source>
        <translation>Générez d&apos;abord le rapport.</translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation>Impossible d&apos;écrire %1.</translation>
    </message>
</context>
<context>
    <name>lodestone::models::RouteModel</name>
    <message>
        <source>The site has no fingerprints to estimate a route against.</source>
        <translation>Le site n&apos;a aucune empreinte par rapport à laquelle estimer un itinéraire.</translation>
    </message>
    <message>
        <source>The site has no recorded walk. Record or import a route with ground truth first.</source>
        <translation>Le site n&apos;a aucun parcours enregistré. Enregistrez ou importez d&apos;abord un itinéraire avec vérité terrain.</translation>
    </message>
    <message>
        <source>No route point could be estimated: %1</source>
        <translation>Aucun point d&apos;itinéraire n&apos;a pu être estimé&#xa0;: %1</translation>
    </message>
    <message>
        <source>N/A</source>
        <translation>N/D</translation>
    </message>
    <message>
        <source>room known
%1</source>
        <translation>pièce connue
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
        <translation>moyenne [m]</translation>
    </message>
    <message>
        <source>median [m]</source>
        <translation>médiane [m]</translation>
    </message>
    <message>
        <source>90th percentile [m]</source>
        <translation>90e centile [m]</translation>
    </message>
    <message>
        <source>min [m]</source>
        <translation>min [m]</translation>
    </message>
    <message>
        <source>max [m]</source>
        <translation>max [m]</translation>
    </message>
    <message>
        <source>&lt; 1 m [%]</source>
        <translation>&lt; 1 m [%]</translation>
    </message>
    <message>
        <source>room [%]</source>
        <translation>pièce [%]</translation>
    </message>
    <message>
        <source>route points</source>
        <translation>points d&apos;itinéraire</translation>
    </message>
</context>
<context>
    <name>lodestone::models::SensorStatisticsModel</name>
    <message>
        <source>Quantity</source>
        <translation>Grandeur</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Valeur</translation>
    </message>
    <message>
        <source>State</source>
        <translation>État</translation>
    </message>
    <message>
        <source>No sensor</source>
        <translation>Aucun capteur</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Source</translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation>Protocole</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Échantillons</translation>
    </message>
    <message>
        <source>Rate (Hz)</source>
        <translation>Fréquence (Hz)</translation>
    </message>
    <message>
        <source>Last sample (s ago)</source>
        <translation>Âge du dernier échantillon (s)</translation>
    </message>
    <message>
        <source>Gaps</source>
        <translation>Lacunes</translation>
    </message>
    <message>
        <source>Dropped (estimated)</source>
        <translation>Perdus (estimation)</translation>
    </message>
    <message>
        <source>Bytes received</source>
        <translation>Octets reçus</translation>
    </message>
    <message>
        <source>Reconnects</source>
        <translation>Reconnexions</translation>
    </message>
    <message>
        <source>Parse errors</source>
        <translation>Erreurs d&apos;analyse</translation>
    </message>
    <message>
        <source>  %1</source>
        <translation>  %1</translation>
    </message>
    <message>
        <source>Start-up lines skipped</source>
        <translation>Lignes de démarrage ignorées</translation>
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
        <translation>Écart type de %1 sur les empreintes du site (article, tableaux VII–VIII)</translation>
    </message>
    <message>
        <source>Grid cells holding at least one fingerprint</source>
        <translation>Cellules de la grille contenant au moins une empreinte</translation>
    </message>
    <message>
        <source>Surveyed cells times the cell area</source>
        <translation>Cellules relevées multipliées par la surface d&apos;une cellule</translation>
    </message>
    <message>
        <source>Sum of the room outlines drawn on the plan</source>
        <translation>Somme des contours de pièces dessinés sur le plan</translation>
    </message>
    <message>
        <source>Fingerprints</source>
        <translation>Empreintes</translation>
    </message>
    <message>
        <source>Surveyed cells</source>
        <translation>Cellules relevées</translation>
    </message>
    <message>
        <source>Cell size [m]</source>
        <translation>Taille de cellule [m]</translation>
    </message>
    <message>
        <source>Surveyed area [m²]</source>
        <translation>Surface relevée [m²]</translation>
    </message>
    <message>
        <source>Room area [m²]</source>
        <translation>Surface des pièces [m²]</translation>
    </message>
</context>
<context>
    <name>lodestone::models::SlamModel</name>
    <message>
        <source>The connected source (%1) delivers magnetometer and IMU samples without odometry.</source>
        <translation>La source connectée (%1) fournit des échantillons de magnétomètre et de centrale inertielle sans odométrie.</translation>
    </message>
    <message>
        <source>No live source is connected.</source>
        <translation>Aucune source en direct n&apos;est connectée.</translation>
    </message>
    <message>
        <source>RatSLAM needs odometry with every reading, and pedestrian dead reckoning needs the whole walk (to pick the heading axis), so live SLAM is not available yet: record the walk, then replay it here with PDR or wheel odometry.</source>
        <translation>RatSLAM nécessite l&apos;odométrie pour chaque mesure, et la navigation à l&apos;estime piétonne a besoin du parcours complet (pour choisir l&apos;axe de cap)&#xa0;: le SLAM en direct n&apos;est donc pas encore disponible. Enregistrez le parcours, puis rejouez-le ici avec la navigation à l&apos;estime piétonne ou l&apos;odométrie des roues.</translation>
    </message>
    <message>
        <source>The input has odometry or readings for only part of its %1 steps.</source>
        <translation>L&apos;entrée n&apos;a d&apos;odométrie ou de mesures que pour une partie de ses %1 pas.</translation>
    </message>
    <message>
        <source>RatSLAM stopped at step %1: %2</source>
        <translation>RatSLAM s&apos;est arrêté au pas %1&#xa0;: %2</translation>
    </message>
    <message>
        <source>Nothing to export: the run has not started.</source>
        <translation>Rien à exporter&#xa0;: l&apos;exécution n&apos;a pas commencé.</translation>
    </message>
    <message>
        <source>Export to %1 failed: %2</source>
        <translation>Échec de l&apos;export vers %1&#xa0;: %2</translation>
    </message>
</context>
<context>
    <name>lodestone::models::SourceManager</name>
    <message>
        <source>The stored calibration of %1 cannot be used: %2</source>
        <translation>L&apos;étalonnage enregistré de %1 ne peut pas être utilisé&#xa0;: %2</translation>
    </message>
</context>
<context>
    <name>lodestone::models::SurveyGuidanceModel</name>
    <message>
        <source>No walkable cells: draw the rooms on the floor plan first.</source>
        <translation>Aucune cellule accessible&#xa0;: dessinez d&apos;abord les pièces sur le plan d&apos;étage.</translation>
    </message>
    <message>
        <source>%1 % of the walkable area known to %2 %3</source>
        <translation>%1 % de la surface accessible connue à %2 %3 près</translation>
    </message>
    <message>
        <source>The map confidence appears after the first 3 cells (%1).</source>
        <translation>La confiance de la carte apparaît après les 3 premières cellules (%1).</translation>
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
        <translation>vide</translation>
    </message>
    <message>
        <source>capturing</source>
        <translation>en acquisition</translation>
    </message>
    <message>
        <source>done</source>
        <translation>terminée</translation>
    </message>
    <message>
        <source>warned</source>
        <translation>signalée</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>%1 is outside the survey area (no room there, or an obstacle).</source>
        <translation>La cellule %1 est hors de la zone de relevé (aucune pièce à cet endroit, ou un obstacle).</translation>
    </message>
    <message>
        <source>Capturing %1: hold the sensor still.</source>
        <translation>Acquisition de la cellule %1&#xa0;: tenez le capteur immobile.</translation>
    </message>
    <message>
        <source>Capture cancelled; nothing was stored.</source>
        <translation>Acquisition annulée&#xa0;; rien n&apos;a été enregistré.</translation>
    </message>
    <message>
        <source>The capture at %1 could not be stored.</source>
        <translation>L&apos;acquisition de la cellule %1 n&apos;a pas pu être enregistrée.</translation>
    </message>
    <message>
        <source>Captured %1: F = %2 µT, largest sd %3 µT.</source>
        <translation>Cellule %1 acquise&#xa0;: F = %2 µT, plus grand écart type %3 µT.</translation>
    </message>
    <message>
        <source>Unstable capture at %1: the sd of %2 is %3 µT (limit %4 µT). The sensor moved or something interfered; re-capture the cell.</source>
        <translation>Acquisition instable de la cellule %1&#xa0;: l&apos;écart type de %2 est de %3 µT (limite %4 µT). Le capteur a bougé ou quelque chose a perturbé la mesure&#xa0;; réacquérez la cellule.</translation>
    </message>
    <message>
        <source>Capture at %1 abandoned: %2 Nothing was stored; it restarts when the sensor streams again.</source>
        <translation>Acquisition de la cellule %1 abandonnée&#xa0;: %2 Rien n&apos;a été enregistré&#xa0;; elle reprendra lorsque le capteur émettra de nouveau.</translation>
    </message>
    <message>
        <source>The sensor is back: resuming the capture at %1.</source>
        <translation>Le capteur est de retour&#xa0;: reprise de l&apos;acquisition de la cellule %1.</translation>
    </message>
    <message>
        <source>%1 of %2 cells (%3 %)</source>
        <translation>%1 cellules sur %2 (%3 %)</translation>
    </message>
    <message numerus="yes">
        <source>, %n unstable</source>
        <translation>
            <numerusform>, %n instable</numerusform>
            <numerusform>, %n instables</numerusform>
        </translation>
    </message>
    <message>
        <source>Survey complete</source>
        <translation>Relevé terminé</translation>
    </message>
    <message>
        <source> (capture time only)</source>
        <translation> (temps d&apos;acquisition uniquement)</translation>
    </message>
    <message>
        <source>Time left: unknown until two cells are captured</source>
        <translation>Temps restant&#xa0;: inconnu tant que deux cellules n&apos;ont pas été acquises</translation>
    </message>
    <message numerus="yes">
        <source>About %n s left</source>
        <translation>
            <numerusform>Environ %n s restante</numerusform>
            <numerusform>Environ %n s restantes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>About %n min left</source>
        <translation>
            <numerusform>Environ %n min restante</numerusform>
            <numerusform>Environ %n min restantes</numerusform>
        </translation>
    </message>
    <message>
        <source>About %1 h %2 min left</source>
        <translation>Environ %1 h %2 min restantes</translation>
    </message>
</context>
<context>
    <name>lodestone::models::SurveyWalkModel</name>
    <message>
        <source>The sensor stopped during the walk: finish it to keep what was recorded, or cancel.</source>
        <translation>Le capteur s&apos;est arrêté pendant le parcours&#xa0;: terminez-le pour conserver ce qui a été enregistré, ou annulez.</translation>
    </message>
    <message>
        <source>Walk cancelled: another site was chosen.</source>
        <translation>Parcours annulé&#xa0;: un autre site a été choisi.</translation>
    </message>
    <message>
        <source>A walk is already being recorded.</source>
        <translation>Un parcours est déjà en cours d&apos;enregistrement.</translation>
    </message>
    <message>
        <source>There is no site to walk in.</source>
        <translation>Il n&apos;y a aucun site à parcourir.</translation>
    </message>
    <message>
        <source>No sensor is streaming: connect one on the Sensor page.</source>
        <translation>Aucun capteur n&apos;émet de flux&#xa0;: connectez-en un sur la page Capteur.</translation>
    </message>
    <message>
        <source>Walk %1</source>
        <translation>Parcours %1</translation>
    </message>
    <message>
        <source>Recording a walk: click the plan where you are each time you pass a landmark.</source>
        <translation>Enregistrement d&apos;un parcours&#xa0;: cliquez sur le plan à l&apos;endroit où vous êtes chaque fois que vous passez un repère.</translation>
    </message>
    <message>
        <source>No sample yet: wait for the sensor.</source>
        <translation>Pas encore d&apos;échantillon&#xa0;: attendez le capteur.</translation>
    </message>
    <message>
        <source>No walk is being recorded.</source>
        <translation>Aucun parcours n&apos;est en cours d&apos;enregistrement.</translation>
    </message>
    <message>
        <source>The walk needs at least two waypoints to place its samples; it was not stored.</source>
        <translation>Le parcours nécessite au moins deux points de passage pour placer ses échantillons&#xa0;; il n&apos;a pas été enregistré.</translation>
    </message>
    <message numerus="yes">
        <source>Walk stored: %n samples.</source>
        <translation>
            <numerusform>Parcours enregistré&#xa0;: %n échantillon.</numerusform>
            <numerusform>Parcours enregistré&#xa0;: %n échantillons.</numerusform>
        </translation>
    </message>
    <message>
        <source>This site has no walks to bin.</source>
        <translation>Ce site n&apos;a aucun parcours à répartir.</translation>
    </message>
    <message numerus="yes">
        <source>Bin %n walk(s)</source>
        <translation>
            <numerusform>Répartir %n parcours</numerusform>
            <numerusform>Répartir %n parcours</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Binned %n walk(s): </source>
        <translation>
            <numerusform>%n parcours réparti&#xa0;: </numerusform>
            <numerusform>%n parcours répartis&#xa0;: </numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n new fingerprint(s)</source>
        <translation>
            <numerusform>%n nouvelle empreinte</numerusform>
            <numerusform>%n nouvelles empreintes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n cell(s) already captured kept</source>
        <translation>
            <numerusform>, %n cellule déjà acquise conservée</numerusform>
            <numerusform>, %n cellules déjà acquises conservées</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>lodestone::report</name>
    <message>
        <source>Error [m]</source>
        <translation>Erreur [m]</translation>
    </message>
    <message>
        <source>Test positions [%]</source>
        <translation>Positions de test [%]</translation>
    </message>
    <message>
        <source>Properties</source>
        <translation>Propriétés</translation>
    </message>
    <message>
        <source>sigma %1 µT, protocol %2, estimate %3, database %4 (%5 fingerprints)</source>
        <translation>sigma %1 µT, protocole %2, estimation %3, base de données %4 (%5 empreintes)</translation>
    </message>
    <message>
        <source>%1, room known</source>
        <translation>%1, pièce connue</translation>
    </message>
    <message>
        <source>Distance along the route [m]</source>
        <translation>Distance le long de l&apos;itinéraire [m]</translation>
    </message>
    <message>
        <source>%1 [µT]</source>
        <translation>%1 [µT]</translation>
    </message>
    <message>
        <source>route</source>
        <translation>itinéraire</translation>
    </message>
    <message>
        <source>fingerprint</source>
        <translation>empreinte</translation>
    </message>
    <message>
        <source>%1, %2: room unknown</source>
        <translation>%1, %2&#xa0;: pièce inconnue</translation>
    </message>
    <message>
        <source>%1: room known</source>
        <translation>%1&#xa0;: pièce connue</translation>
    </message>
    <message>
        <source>Lodestone evaluation report</source>
        <translation>Rapport d&apos;évaluation Lodestone</translation>
    </message>
    <message>
        <source>Project: %1</source>
        <translation>Projet&#xa0;: %1</translation>
    </message>
    <message>
        <source>(unnamed)</source>
        <translation>(sans nom)</translation>
    </message>
    <message>
        <source>Algorithm 1 with the Gaussian kernel exp(-(z - z_db)^2 / (2 sigma^2)); sigma %1 µT; feasibility protocol %2 (%3); estimate %4; route points every %5.</source>
        <translation>Algorithme 1 avec le noyau gaussien exp(-(z - z_db)^2 / (2 sigma^2))&#xa0;; sigma %1 µT&#xa0;; protocole de faisabilité %2 (%3)&#xa0;; estimation %4&#xa0;; un point d&apos;itinéraire par %5.</translation>
    </message>
    <message>
        <source>each test fingerprint left out of the database</source>
        <translation>chaque empreinte de test est exclue de la base de données</translation>
    </message>
    <message>
        <source>each test fingerprint kept in the database, as the paper</source>
        <translation>chaque empreinte de test est conservée dans la base de données, comme dans l&apos;article</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>sample</source>
        <translation>échantillon</translation>
    </message>
    <message>
        <source>Site %1</source>
        <translation>Site %1</translation>
    </message>
    <message>
        <source>%1 fingerprints in %2 rooms; H and Z are %3.</source>
        <translation>%1 empreintes dans %2 pièces&#xa0;; H et Z sont %3.</translation>
    </message>
    <message>
        <source>tilt-compensated</source>
        <translation>compensés en inclinaison</translation>
    </message>
    <message>
        <source>in the sensor frame (H&apos;, Z&apos;)</source>
        <translation>dans le repère du capteur (H&apos;, Z&apos;)</translation>
    </message>
    <message>
        <source>%1: F cell map</source>
        <translation>%1&#xa0;: carte de F par cellules</translation>
    </message>
    <message>
        <source>Figure %1. Heatmap of F [µT], database %2 (%3 fingerprints), slashed cells unsurveyed.</source>
        <translation>Figure %1. Carte de chaleur de F [µT], base de données %2 (%3 empreintes), cellules hachurées non relevées.</translation>
    </message>
    <message>
        <source>No Table X for %1: %2.</source>
        <translation>Pas de tableau X pour %1&#xa0;: %2.</translation>
    </message>
    <message>
        <source>Table X</source>
        <translation>Tableau X</translation>
    </message>
    <message>
        <source>Table IX</source>
        <translation>Tableau IX</translation>
    </message>
    <message>
        <source>room known</source>
        <translation>pièce connue</translation>
    </message>
    <message>
        <source>room unknown</source>
        <translation>pièce inconnue</translation>
    </message>
    <message>
        <source>%1. %2, %3: components F | %4 | %5; %6.</source>
        <translation>%1. %2, %3&#xa0;: composantes F | %4 | %5&#xa0;; %6.</translation>
    </message>
    <message>
        <source>CDF of the error, %1, %2</source>
        <translation>CDF de l&apos;erreur, %1, %2</translation>
    </message>
    <message>
        <source>Figure %1. Cumulative distribution of the error (%2, %3): green F, blue %4, red %5; %6.</source>
        <translation>Figure %1. Distribution cumulée de l&apos;erreur (%2, %3)&#xa0;: vert F, bleu %4, rouge %5&#xa0;; %6.</translation>
    </message>
    <message>
        <source>route %1, sigma %2 µT, estimate %3, points every %4, database %5 (%6 fingerprints)</source>
        <translation>itinéraire %1, sigma %2 µT, estimation %3, un point par %4, base de données %5 (%6 empreintes)</translation>
    </message>
    <message>
        <source>room known, %1</source>
        <translation>pièce connue, %1</translation>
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
        <translation>Pièce connue</translation>
    </message>
    <message>
        <source>Table XI. Route estimation, %1.</source>
        <translation>Tableau XI. Estimation d&apos;itinéraire, %1.</translation>
    </message>
    <message>
        <source>CDF of the route error, %1</source>
        <translation>CDF de l&apos;erreur d&apos;itinéraire, %1</translation>
    </message>
    <message>
        <source>Figure %1. Cumulative distribution of the route error; solid global, dashed room known; %2.</source>
        <translation>Figure %1. Distribution cumulée de l&apos;erreur d&apos;itinéraire&#xa0;; trait plein global, tirets pièce connue&#xa0;; %2.</translation>
    </message>
    <message>
        <source>Figure %1. True route (blue) and estimated route (green) over the F map, for the component set with the lowest global mean error (named above the maps); left room unknown, right room known; %2.</source>
        <translation>Figure %1. Itinéraire réel (bleu) et itinéraire estimé (vert) sur la carte de F, pour le jeu de composantes ayant la plus faible erreur moyenne globale (indiqué au-dessus des cartes)&#xa0;; à gauche pièce inconnue, à droite pièce connue&#xa0;; %2.</translation>
    </message>
    <message>
        <source>correlation route vs fingerprint: X&apos; %1, Y&apos; %2, Z&apos; %3, F %4; mean of X&apos;, Y&apos;, Z&apos; %5 (the paper: 0.93); %6 route points within one grid cell of a fingerprint, %7 farther</source>
        <translation>corrélation itinéraire / empreinte&#xa0;: X&apos; %1, Y&apos; %2, Z&apos; %3, F %4&#xa0;; moyenne de X&apos;, Y&apos;, Z&apos; %5 (l&apos;article&#xa0;: 0,93)&#xa0;; %6 points d&apos;itinéraire à moins d&apos;une cellule de grille d&apos;une empreinte, %7 plus éloignés</translation>
    </message>
    <message>
        <source>%1 along %2 and at the same fingerprints</source>
        <translation>%1 le long de %2 et aux mêmes empreintes</translation>
    </message>
    <message>
        <source>Figure %1. %2 along the route and the fingerprint at the same positions; %3; %4.</source>
        <translation>Figure %1. %2 le long de l&apos;itinéraire et l&apos;empreinte aux mêmes positions&#xa0;; %3&#xa0;; %4.</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>impossible d&apos;écrire %1&#xa0;: %2</translation>
    </message>
    <message>
        <source>writing %1 failed</source>
        <translation>échec de l&apos;écriture de %1</translation>
    </message>
    <message>
        <source>%1 fingerprints in 1 room; H and Z are %2.</source>
        <translation>%1 empreintes dans 1 pièce&#xa0;; H et Z sont %2.</translation>
    </message>
    <message>
        <source>%1 fingerprints, no rooms marked; H and Z are %2.</source>
        <translation>%1 empreintes, aucune pièce marquée&#xa0;; H et Z sont %2.</translation>
    </message>
    <message>
        <source>steps detected on the walk&apos;s accelerometer (PDR)</source>
        <translation>pas détectés sur l&apos;accéléromètre du parcours (PDR)</translation>
    </message>
    <message>
        <source>simulated from the ground truth with drift (truth-noise)</source>
        <translation>simulée depuis la vérité terrain avec dérive (truth-noise)</translation>
    </message>
    <message>
        <source>Tracking</source>
        <translation>Suivi</translation>
    </message>
    <message>
        <source>Dead reckoning</source>
        <translation>Navigation à l&apos;estime</translation>
    </message>
    <message>
        <source>Tracking of route %1: particle filter on the F map (%2) from the true start, odometry %3; %4 lost events; errors every 1 s, beside the odometry alone.</source>
        <translation>Suivi de la route %1&#xa0;: filtre particulaire sur la carte F (%2) depuis le vrai départ, odométrie %3&#xa0;; %4 pertes&#xa0;; erreurs toutes les 1 s, à côté de l&apos;odométrie seule.</translation>
    </message>
    <message>
        <source>Route %1 not tracked: %2</source>
        <translation>Route %1 non suivie&#xa0;: %2</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors</name>
    <message>
        <source>Unknown option &apos;%1&apos; for a %2: source (known: %3).</source>
        <translation>Option «&#xa0;%1&#xa0;» inconnue pour une source %2: (connues&#xa0;: %3).</translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; must be a number from %3 to %4.</source>
        <translation>«&#xa0;%1=%2&#xa0;» doit être un nombre de %3 à %4.</translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; needs three value indices, like %1=0,1,2.</source>
        <translation>«&#xa0;%1=%2&#xa0;» nécessite trois indices de valeur, comme %1=0,1,2.</translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; is not a UUID.</source>
        <translation>«&#xa0;%1=%2&#xa0;» n&apos;est pas un UUID.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; applies only with protocol=shimmer3.</source>
        <translation>«&#xa0;%1&#xa0;» ne s&apos;applique qu&apos;avec protocol=shimmer3.</translation>
    </message>
    <message>
        <source>&apos;calibration=%1&apos;: use device or datasheet.</source>
        <translation>«&#xa0;calibration=%1&#xa0;»&#xa0;: utilisez device ou datasheet.</translation>
    </message>
    <message>
        <source>protocol=%1 is a BLE profile; use a ble: source.</source>
        <translation>protocol=%1 est un profil BLE&#xa0;; utilisez une source ble:.</translation>
    </message>
    <message>
        <source>profile=gatt needs the notify characteristic: char=UUID.</source>
        <translation>profile=gatt nécessite la caractéristique de notification&#xa0;: char=UUID.</translation>
    </message>
    <message>
        <source>&apos;type=%1&apos;: use float32, int16, uint16 or int32.</source>
        <translation>«&#xa0;type=%1&#xa0;»&#xa0;: utilisez float32, int16, uint16 ou int32.</translation>
    </message>
    <message>
        <source>&apos;unit=%1&apos; is not a magnetometer unit (ut, nt, gauss, mg, counts).</source>
        <translation>«&#xa0;unit=%1&#xa0;» n&apos;est pas une unité de magnétomètre (ut, nt, gauss, mg, counts).</translation>
    </message>
    <message>
        <source>&apos;accel_unit=%1&apos;: use g or ms2.</source>
        <translation>«&#xa0;accel_unit=%1&#xa0;»&#xa0;: utilisez g ou ms2.</translation>
    </message>
    <message>
        <source>The Nordic UART Service carries text lines: use a line protocol (motioncal, vectornav, xyz, numeric) or auto.</source>
        <translation>Le service Nordic UART transporte des lignes de texte&#xa0;: utilisez un protocole par lignes (motioncal, vectornav, xyz, numeric) ou auto.</translation>
    </message>
    <message>
        <source>Unknown BLE profile &apos;%1&apos; (thingy52, nus, sciencejournal, gatt).</source>
        <translation>Profil BLE «&#xa0;%1&#xa0;» inconnu (thingy52, nus, sciencejournal, gatt).</translation>
    </message>
    <message>
        <source>&apos;random=%1&apos;: use 1 or 0.</source>
        <translation>«&#xa0;random=%1&#xa0;»&#xa0;: utilisez 1 ou 0.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a Bluetooth address (expected AA:BB:CC:DD:EE:FF).</source>
        <translation>«&#xa0;%1&#xa0;» n&apos;est pas une adresse Bluetooth (format attendu AA:BB:CC:DD:EE:FF).</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a Bluetooth source.</source>
        <translation>«&#xa0;%1&#xa0;» n&apos;est pas une source Bluetooth.</translation>
    </message>
    <message>
        <source>Protocol options rejected: %1</source>
        <translation>Options de protocole refusées&#xa0;: %1</translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; is not a number.</source>
        <translation>«&#xa0;%1=%2&#xa0;» n&apos;est pas un nombre.</translation>
    </message>
    <message>
        <source>&apos;%1=%2&apos; needs three column numbers from 0 to %3, like %1=0,1,2.</source>
        <translation>«&#xa0;%1=%2&#xa0;» nécessite trois numéros de colonne de 0 à %3, comme %1=0,1,2.</translation>
    </message>
    <message>
        <source>Unknown protocol &apos;%1&apos; (motioncal, vectornav, xyz, numeric, shimmer3, or auto).</source>
        <translation>Protocole «&#xa0;%1&#xa0;» inconnu (motioncal, vectornav, xyz, numeric, shimmer3 ou auto).</translation>
    </message>
    <message>
        <source>&apos;%1&apos; applies only with protocol=%2.</source>
        <translation>«&#xa0;%1&#xa0;» ne s&apos;applique qu&apos;avec protocol=%2.</translation>
    </message>
    <message>
        <source>&apos;counts_per_ut&apos; must be positive.</source>
        <translation>«&#xa0;counts_per_ut&#xa0;» doit être positif.</translation>
    </message>
    <message>
        <source>&apos;sep=%1&apos;: use auto, comma, semicolon, tab or space.</source>
        <translation>«&#xa0;sep=%1&#xa0;»&#xa0;: utilisez auto, comma, semicolon, tab ou space.</translation>
    </message>
    <message>
        <source>&apos;lines=%1&apos;: use raw, uni or auto.</source>
        <translation>«&#xa0;lines=%1&#xa0;»&#xa0;: utilisez raw, uni ou auto.</translation>
    </message>
    <message>
        <source>&apos;checksum=%1&apos;: use required or optional.</source>
        <translation>«&#xa0;checksum=%1&#xa0;»&#xa0;: utilisez required ou optional.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a source URI: it needs a scheme (serial:, bt:, ble:, replay:, sim:).</source>
        <translation>«&#xa0;%1&#xa0;» n&apos;est pas un URI de source&#xa0;: il faut un schéma (serial:, bt:, ble:, replay:, sim:).</translation>
    </message>
    <message>
        <source>Option &apos;%1&apos; needs the form key=value.</source>
        <translation>L&apos;option «&#xa0;%1&#xa0;» doit avoir la forme clé=valeur.</translation>
    </message>
    <message>
        <source>Option &apos;%1&apos; is given twice.</source>
        <translation>L&apos;option «&#xa0;%1&#xa0;» est indiquée deux fois.</translation>
    </message>
    <message>
        <source>A serial: source needs a device path, like serial:/dev/ttyUSB0.</source>
        <translation>Une source serial: nécessite un chemin de périphérique, comme serial:/dev/ttyUSB0.</translation>
    </message>
    <message>
        <source>&apos;baud=%1&apos; is not a baud rate.</source>
        <translation>«&#xa0;baud=%1&#xa0;» n&apos;est pas un débit en bauds.</translation>
    </message>
    <message>
        <source>A bt: source needs a device address, like bt:00:11:22:33:44:55.</source>
        <translation>Une source bt: nécessite une adresse d&apos;appareil, comme bt:00:11:22:33:44:55.</translation>
    </message>
    <message>
        <source>A ble: source needs a device address, like ble:C0:11:22:33:44:55.</source>
        <translation>Une source ble: nécessite une adresse d&apos;appareil, comme ble:C0:11:22:33:44:55.</translation>
    </message>
    <message>
        <source>A replay: source needs a file, like replay:walk.csv.</source>
        <translation>Une source replay: nécessite un fichier, comme replay:walk.csv.</translation>
    </message>
    <message>
        <source>&apos;speed&apos; must be 0 (as fast as possible) or positive.</source>
        <translation>«&#xa0;speed&#xa0;» doit valoir 0 (aussi vite que possible) ou être positif.</translation>
    </message>
    <message>
        <source>The simulator knows one site: use sim:demo.</source>
        <translation>Le simulateur connaît un seul site&#xa0;: utilisez sim:demo.</translation>
    </message>
    <message>
        <source>&apos;rate&apos; must be in (0, 1000] Hz.</source>
        <translation>«&#xa0;rate&#xa0;» doit être dans ]0, 1000] Hz.</translation>
    </message>
    <message>
        <source>&apos;noise&apos; must not be negative.</source>
        <translation>«&#xa0;noise&#xa0;» ne doit pas être négatif.</translation>
    </message>
    <message>
        <source>&apos;seed&apos; must be a whole number.</source>
        <translation>«&#xa0;seed&#xa0;» doit être un nombre entier.</translation>
    </message>
    <message>
        <source>&apos;offset&apos; needs three values in uT, like offset=10,-5,3.</source>
        <translation>«&#xa0;offset&#xa0;» nécessite trois valeurs en uT, comme offset=10,-5,3.</translation>
    </message>
    <message>
        <source>Unknown source scheme &apos;%1:&apos; (serial:, bt:, ble:, replay:, sim:).</source>
        <translation>Schéma de source «&#xa0;%1:&#xa0;» inconnu (serial:, bt:, ble:, replay:, sim:).</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::BleSource</name>
    <message>
        <source>No BLE connection to %1 within %2 s. Is it switched on and in range?</source>
        <translation>Aucune connexion BLE à %1 en %2 s. Est-il allumé et à portée&#xa0;?</translation>
    </message>
    <message>
        <source>BLE device %1 is not known to this computer. Scan for it first.</source>
        <translation>L&apos;appareil BLE %1 n&apos;est pas connu de cet ordinateur. Recherchez-le d&apos;abord.</translation>
    </message>
    <message>
        <source>No usable Bluetooth adapter (is Bluetooth on?).</source>
        <translation>Aucun adaptateur Bluetooth utilisable (le Bluetooth est-il activé&#xa0;?).</translation>
    </message>
    <message>
        <source>Could not connect to %1 (out of range, switched off, connected to another host, or Bluetooth is off).</source>
        <translation>Impossible de se connecter à %1 (hors de portée, éteint, connecté à un autre hôte, ou Bluetooth désactivé).</translation>
    </message>
    <message>
        <source>%1 closed the connection.</source>
        <translation>%1 a fermé la connexion.</translation>
    </message>
    <message>
        <source>%1 refused access (pairing needed?).</source>
        <translation>%1 a refusé l&apos;accès (appairage nécessaire&#xa0;?).</translation>
    </message>
    <message>
        <source>Lodestone is not allowed to use Bluetooth.</source>
        <translation>Lodestone n&apos;est pas autorisé à utiliser le Bluetooth.</translation>
    </message>
    <message>
        <source>The BLE connection to %1 failed.</source>
        <translation>La connexion BLE à %1 a échoué.</translation>
    </message>
    <message>
        <source>(Detail: %1)</source>
        <translation>(Détail&#xa0;: %1)</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a Bluetooth address (expected AA:BB:CC:DD:EE:FF).</source>
        <translation>«&#xa0;%1&#xa0;» n&apos;est pas une adresse Bluetooth (format attendu AA:BB:CC:DD:EE:FF).</translation>
    </message>
    <message>
        <source>%1 has no service %2. Is it the right device and profile?</source>
        <translation>%1 n&apos;a pas de service %2. Est-ce le bon appareil et le bon profil&#xa0;?</translation>
    </message>
    <message>
        <source>No service of %1 has the characteristic %2.</source>
        <translation>Aucun service de %1 n&apos;a la caractéristique %2.</translation>
    </message>
    <message>
        <source>The service %1 of %2 has no characteristic %3.</source>
        <translation>Le service %1 de %2 n&apos;a pas de caractéristique %3.</translation>
    </message>
    <message>
        <source>The characteristic %1 of %2 cannot notify.</source>
        <translation>La caractéristique %1 de %2 ne peut pas émettre de notifications.</translation>
    </message>
    <message>
        <source>%1 has no writable motion configuration; its raw-data rate is left as it is.</source>
        <translation>%1 n&apos;a pas de configuration de mouvement modifiable&#xa0;; sa fréquence de données brutes reste inchangée.</translation>
    </message>
    <message>
        <source>Enabling notifications on %1 reported an error; waiting for data anyway.</source>
        <translation>L&apos;activation des notifications sur %1 a signalé une erreur&#xa0;; attente des données malgré tout.</translation>
    </message>
    <message>
        <source>Writing to %1 failed.</source>
        <translation>L&apos;écriture vers %1 a échoué.</translation>
    </message>
    <message>
        <source>Service discovery on %1 failed.</source>
        <translation>La découverte des services de %1 a échoué.</translation>
    </message>
    <message>
        <source>%1 disconnected during service discovery.</source>
        <translation>%1 s&apos;est déconnecté pendant la découverte des services.</translation>
    </message>
    <message>
        <source>Lost the BLE connection to %1.</source>
        <translation>Connexion BLE à %1 perdue.</translation>
    </message>
    <message numerus="yes">
        <source>Gave up after %n reconnection attempt(s).</source>
        <translation>
            <numerusform>Abandon après %n tentative de reconnexion.</numerusform>
            <numerusform>Abandon après %n tentatives de reconnexion.</numerusform>
        </translation>
    </message>
    <message>
        <source>Reconnecting in %1 s (attempt %2).</source>
        <translation>Reconnexion dans %1 s (tentative %2).</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::BluetoothClassicSource</name>
    <message>
        <source>Bluetooth device %1 is not known to this computer. Pair it first (`bluetoothctl pair %1`) or scan for it.</source>
        <translation>L&apos;appareil Bluetooth %1 n&apos;est pas connu de cet ordinateur. Appairez-le d&apos;abord (`bluetoothctl pair %1`) ou recherchez-le.</translation>
    </message>
    <message>
        <source>%1 offers no serial port (SPP) service.</source>
        <translation>%1 ne propose aucun service de port série (SPP).</translation>
    </message>
    <message>
        <source>%1 closed the connection.</source>
        <translation>%1 a fermé la connexion.</translation>
    </message>
    <message>
        <source>The Bluetooth link to %1 failed (out of range or switched off?).</source>
        <translation>La liaison Bluetooth avec %1 a échoué (hors de portée ou éteint&#xa0;?).</translation>
    </message>
    <message>
        <source>Lodestone is not allowed to use Bluetooth.</source>
        <translation>Lodestone n&apos;est pas autorisé à utiliser le Bluetooth.</translation>
    </message>
    <message>
        <source>This system does not support RFCOMM connections.</source>
        <translation>Ce système ne prend pas en charge les connexions RFCOMM.</translation>
    </message>
    <message>
        <source>Could not connect to %1 over Bluetooth.</source>
        <translation>Impossible de se connecter à %1 en Bluetooth.</translation>
    </message>
    <message>
        <source>(Detail: %1)</source>
        <translation>(Détail&#xa0;: %1)</translation>
    </message>
    <message>
        <source>stop streaming</source>
        <translation>arrêt du flux</translation>
    </message>
    <message>
        <source>inquiry</source>
        <translation>interrogation</translation>
    </message>
    <message>
        <source>set sensors</source>
        <translation>choix des capteurs</translation>
    </message>
    <message>
        <source>set sampling rate</source>
        <translation>réglage de la fréquence d&apos;échantillonnage</translation>
    </message>
    <message>
        <source>calibration read-out</source>
        <translation>lecture de l&apos;étalonnage</translation>
    </message>
    <message>
        <source>start streaming</source>
        <translation>démarrage du flux</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a Bluetooth address (expected AA:BB:CC:DD:EE:FF).</source>
        <translation>«&#xa0;%1&#xa0;» n&apos;est pas une adresse Bluetooth (format attendu AA:BB:CC:DD:EE:FF).</translation>
    </message>
    <message>
        <source>%1 did not answer the Shimmer3 &quot;%2&quot; command within %3 s. Is it a Shimmer3 with BtStream firmware (protocol=shimmer3)?</source>
        <translation>%1 n&apos;a pas répondu à la commande Shimmer3 «&#xa0;%2&#xa0;» en %3 s. Est-ce un Shimmer3 avec le micrologiciel BtStream (protocol=shimmer3)&#xa0;?</translation>
    </message>
    <message>
        <source>No connection to %1 within %2 s. Is it switched on, in range and paired?</source>
        <translation>Aucune connexion à %1 en %2 s. Est-il allumé, à portée et appairé&#xa0;?</translation>
    </message>
    <message>
        <source>Lost the Bluetooth connection to %1.</source>
        <translation>Connexion Bluetooth à %1 perdue.</translation>
    </message>
    <message numerus="yes">
        <source>Gave up after %n reconnection attempt(s).</source>
        <translation>
            <numerusform>Abandon après %n tentative de reconnexion.</numerusform>
            <numerusform>Abandon après %n tentatives de reconnexion.</numerusform>
        </translation>
    </message>
    <message>
        <source>Reconnecting in %1 s (attempt %2).</source>
        <translation>Reconnexion dans %1 s (tentative %2).</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::BluetoothScanner</name>
    <message>
        <source>Bluetooth is off. Turn it on (system settings, or `bluetoothctl power on`) and scan again.</source>
        <translation>Le Bluetooth est désactivé. Activez-le (paramètres du système, ou `bluetoothctl power on`) et relancez la recherche.</translation>
    </message>
    <message>
        <source>No Bluetooth adapter found. Plug one in, or check that it is not blocked (`rfkill list`).</source>
        <translation>Aucun adaptateur Bluetooth trouvé. Branchez-en un ou vérifiez qu&apos;il n&apos;est pas bloqué (`rfkill list`).</translation>
    </message>
    <message>
        <source>Cannot talk to the Bluetooth service. Check that bluetoothd is running (`systemctl status bluetooth`).</source>
        <translation>Impossible de communiquer avec le service Bluetooth. Vérifiez que bluetoothd est en cours d&apos;exécution (`systemctl status bluetooth`).</translation>
    </message>
    <message>
        <source>Lodestone is not allowed to use Bluetooth. Grant the Bluetooth permission and scan again.</source>
        <translation>Lodestone n&apos;est pas autorisé à utiliser le Bluetooth. Accordez l&apos;autorisation Bluetooth et relancez la recherche.</translation>
    </message>
    <message>
        <source>Bluetooth scanning needs the location service, which is off.</source>
        <translation>La recherche Bluetooth nécessite le service de localisation, qui est désactivé.</translation>
    </message>
    <message>
        <source>Bluetooth discovery is not supported on this system.</source>
        <translation>La découverte Bluetooth n&apos;est pas prise en charge sur ce système.</translation>
    </message>
    <message>
        <source>Bluetooth discovery failed.</source>
        <translation>La découverte Bluetooth a échoué.</translation>
    </message>
    <message>
        <source>(Detail: %1)</source>
        <translation>(Détail&#xa0;: %1)</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::ParsedStreamSource</name>
    <message>
        <source>No known sensor protocol in the first %1 bytes (%2). Check the baud rate, or choose the protocol by hand.</source>
        <translation>Aucun protocole de capteur connu dans les %1 premiers octets (%2). Vérifiez le débit en bauds ou choisissez le protocole manuellement.</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::RawLogRecorder</name>
    <message>
        <source>There is no source to record.</source>
        <translation>Il n&apos;y a aucune source à enregistrer.</translation>
    </message>
    <message>
        <source>Cannot write %1: the folder %2 does not exist or is not writable.</source>
        <translation>Impossible d&apos;écrire %1&#xa0;: le dossier %2 n&apos;existe pas ou n&apos;est pas accessible en écriture.</translation>
    </message>
    <message>
        <source>Recording stopped: %1</source>
        <translation>Enregistrement arrêté&#xa0;: %1</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::ReplaySource</name>
    <message numerus="yes">
        <source>%n bad line(s) skipped; the first, line %1: %2</source>
        <translation>
            <numerusform>%n ligne invalide ignorée&#xa0;; la première, ligne %1&#xa0;: %2</numerusform>
            <numerusform>%n lignes invalides ignorées&#xa0;; la première, ligne %1&#xa0;: %2</numerusform>
        </translation>
    </message>
    <message>
        <source>the unfinished last line was dropped</source>
        <translation>la dernière ligne, incomplète, a été supprimée</translation>
    </message>
    <message>
        <source>%1 holds no samples to replay.</source>
        <translation>%1 ne contient aucun échantillon à rejouer.</translation>
    </message>
    <message>
        <source>The walk &quot;%1&quot; has no samples to replay.</source>
        <translation>Le parcours «&#xa0;%1&#xa0;» n&apos;a aucun échantillon à rejouer.</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::SampleSource</name>
    <message>
        <source>Disconnected</source>
        <translation>Déconnecté</translation>
    </message>
    <message>
        <source>Connecting</source>
        <translation>Connexion</translation>
    </message>
    <message>
        <source>Streaming</source>
        <translation>Flux actif</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Erreur</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::SerialSource</name>
    <message>
        <source> (SN %1)</source>
        <translation> (n° de série %1)</translation>
    </message>
    <message>
        <source>%1 does not accept %2 baud: %3</source>
        <translation>%1 n&apos;accepte pas %2 bauds&#xa0;: %3</translation>
    </message>
    <message>
        <source>cannot set %1 baud 8N1: %2</source>
        <translation>impossible de régler %1 bauds 8N1&#xa0;: %2</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>Impossible d&apos;ouvrir %1&#xa0;: %2</translation>
    </message>
    <message>
        <source>the device stopped answering reads</source>
        <translation>le périphérique ne répond plus aux lectures</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1&#xa0;: %2</translation>
    </message>
    <message>
        <source>%1 disconnected: %2</source>
        <translation>%1 déconnecté&#xa0;: %2</translation>
    </message>
    <message>
        <source>%1 disconnected (%2); reconnecting.</source>
        <translation>%1 déconnecté (%2)&#xa0;; reconnexion.</translation>
    </message>
</context>
<context>
    <name>lodestone::sensors::SimulatedSource</name>
    <message>
        <source>The simulated sensor needs a positive sample rate.</source>
        <translation>Le capteur simulé nécessite une fréquence d&apos;échantillonnage positive.</translation>
    </message>
    <message>
        <source>A simulated path needs at least one point and a positive speed.</source>
        <translation>Un trajet simulé nécessite au moins un point et une vitesse positive.</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Geomagnetic indoor surveying and localization</source>
        <translation>Relevé géomagnétique en intérieur et localisation</translation>
    </message>
    <message>
        <source>Interface language: en, nl, fr or de (default: the system&apos;s)</source>
        <translation>Langue de l&apos;interface&#xa0;: en, nl, fr ou de (par défaut&#xa0;: celle du système)</translation>
    </message>
    <message>
        <source>Project file to open (default: the demo site)</source>
        <translation>Fichier de projet à ouvrir (par défaut&#xa0;: le site de démonstration)</translation>
    </message>
    <message>
        <source>Cannot open project</source>
        <translation>Impossible d&apos;ouvrir le projet</translation>
    </message>
    <message>
        <source>Showing the built-in demo site instead.</source>
        <translation>Affichage du site de démonstration intégré à la place.</translation>
    </message>
</context>
</TS>
