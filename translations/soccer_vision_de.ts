<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>ErrorText</name>
    <message>
        <source>%1: no such file or folder</source>
        <translation>%1: keine solche Datei und kein solcher Ordner</translation>
    </message>
    <message>
        <source>%1: no such folder</source>
        <translation>%1: kein solcher Ordner</translation>
    </message>
    <message>
        <source>%1: not a folder</source>
        <translation>%1: kein Ordner</translation>
    </message>
    <message>
        <source>%1: is a folder, not a file</source>
        <translation>%1: ist ein Ordner, keine Datei</translation>
    </message>
    <message>
        <source>%1: cannot read (%2)</source>
        <translation>%1: kann nicht gelesen werden (%2)</translation>
    </message>
    <message>
        <source>%1: cannot write (%2)</source>
        <translation>%1: kann nicht geschrieben werden (%2)</translation>
    </message>
    <message>
        <source>%1: the file is empty</source>
        <translation>%1: die Datei ist leer</translation>
    </message>
    <message>
        <source>%1: cannot be read as YAML (%2)</source>
        <translation>%1: kann nicht als YAML gelesen werden (%2)</translation>
    </message>
    <message>
        <source>%1: bad value (%2)</source>
        <translation>%1: ungültiger Wert (%2)</translation>
    </message>
    <message>
        <source>%1: unknown key</source>
        <translation>%1: unbekannter Schlüssel</translation>
    </message>
    <message>
        <source>%1: no images (png, jpg, bmp, ppm, tif) in this folder</source>
        <translation>%1: keine Bilder (png, jpg, bmp, ppm, tif) in diesem Ordner</translation>
    </message>
    <message>
        <source>%1: cannot decode the image</source>
        <translation>%1: das Bild kann nicht dekodiert werden</translation>
    </message>
    <message>
        <source>%1: cannot open as a video (unknown format or codec)</source>
        <translation>%1: kann nicht als Video geöffnet werden (unbekanntes Format oder unbekannter Codec)</translation>
    </message>
    <message>
        <source>%1: no such camera device (is it plugged in?)</source>
        <translation>%1: kein solches Kameragerät (ist sie angeschlossen?)</translation>
    </message>
    <message>
        <source>%1: cannot open the camera (%2)</source>
        <translation>%1: die Kamera kann nicht geöffnet werden (%2)</translation>
    </message>
    <message>
        <source>no input given</source>
        <translation>keine Eingabe angegeben</translation>
    </message>
    <message>
        <source>%1: no frame of this video decodes (truncated, or not a video)</source>
        <translation>%1: kein Bild dieses Videos lässt sich dekodieren (abgeschnitten oder kein Video)</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Monocular soccer vision: live view, calibration and tuning</source>
        <translation>Monokulare Fußball-Bildverarbeitung: Live-Ansicht, Kalibrierung und Einstellung</translation>
    </message>
    <message>
        <source>recording, folder of images, video file, or camera:N</source>
        <translation>Aufnahme, Bilderordner, Videodatei oder camera:N</translation>
    </message>
    <message>
        <source>camera file (OpenCV or ROS YAML)</source>
        <translation>Kameradatei (OpenCV- oder ROS-YAML)</translation>
    </message>
    <message>
        <source>pipeline config (YAML)</source>
        <translation>Pipeline-Konfiguration (YAML)</translation>
    </message>
    <message>
        <source>language of the interface: de or en (default: the system&apos;s)</source>
        <translation>Sprache der Oberfläche: de oder en (Standard: die des Systems)</translation>
    </message>
    <message>
        <source>save a screenshot of the window and quit</source>
        <translation>ein Bildschirmfoto des Fensters speichern und beenden</translation>
    </message>
    <message>
        <source>with --screenshot: frames to process first (default 3)</source>
        <translation>mit --screenshot: so viele Bilder zuerst verarbeiten (Standard 3)</translation>
    </message>
    <message>
        <source>Soccer Vision</source>
        <translation>Soccer Vision</translation>
    </message>
    <message>
        <source>--lang %1: expected de or en</source>
        <translation>--lang %1: de oder en erwartet</translation>
    </message>
    <message>
        <source>--frames %1: expected a number from 1 to 10000</source>
        <translation>--frames %1: eine Zahl von 1 bis 10000 erwartet</translation>
    </message>
    <message>
        <source>The last camera file could not be read: %1</source>
        <translation>Die zuletzt benutzte Kameradatei konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>The last pipeline config could not be read, the defaults are used: %1</source>
        <translation>Die zuletzt benutzte Pipeline-Konfiguration konnte nicht gelesen werden, es gelten die Standardwerte: %1</translation>
    </message>
    <message>
        <source>raise this panel: pipeline, colours, parameters, samples, kinematics, intrinsics</source>
        <translation>dieses Panel nach vorn holen: pipeline, colours, parameters, samples, kinematics, intrinsics</translation>
    </message>
    <message>
        <source>--panel %1: no such panel (%2)</source>
        <translation>--panel %1: kein solches Panel (%2)</translation>
    </message>
</context>
<context>
    <name>sv::app::MainWindow</name>
    <message>
        <source>Soccer Vision</source>
        <translation>Soccer Vision</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>Horizon</source>
        <translation>Horizont</translation>
    </message>
    <message>
        <source>Field boundary</source>
        <translation>Feldgrenze</translation>
    </message>
    <message>
        <source>Ball</source>
        <translation>Ball</translation>
    </message>
    <message>
        <source>Field lines</source>
        <translation>Feldlinien</translation>
    </message>
    <message>
        <source>Centre circle</source>
        <translation>Mittelkreis</translation>
    </message>
    <message>
        <source>Goal posts</source>
        <translation>Torpfosten</translation>
    </message>
    <message>
        <source>Obstacles</source>
        <translation>Hindernisse</translation>
    </message>
    <message>
        <source>Recording stopped: %1</source>
        <translation>Aufnahme beendet: %1</translation>
    </message>
    <message>
        <source>End of %1</source>
        <translation>Ende von %1</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
    <message>
        <source>&amp;Play</source>
        <translation>&amp;Abspielen</translation>
    </message>
    <message>
        <source>Rendering the demo recording (once; it is kept in %1): frame %2 of %3</source>
        <translation>Die Demo-Aufnahme wird gerendert (einmalig; sie bleibt in %1): Bild %2 von %3</translation>
    </message>
    <message>
        <source>Cannot open the demo recording: %1</source>
        <translation>Die Demo-Aufnahme kann nicht geöffnet werden: %1</translation>
    </message>
    <message>
        <source>No input. Open a recording, a folder of images, a video or a camera from the File menu.</source>
        <translation>Keine Eingabe. Öffnen Sie eine Aufnahme, einen Bilderordner, ein Video oder eine Kamera über das Menü Datei.</translation>
    </message>
    <message>
        <source>Open a recording or a folder of images</source>
        <translation>Aufnahme oder Bilderordner öffnen</translation>
    </message>
    <message>
        <source>Open a video</source>
        <translation>Video öffnen</translation>
    </message>
    <message>
        <source>Videos (*.avi *.mp4 *.mkv *.mov);;All files (*)</source>
        <translation>Videos (*.avi *.mp4 *.mkv *.mov);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Open a camera</source>
        <translation>Kamera öffnen</translation>
    </message>
    <message>
        <source>Device (index or /dev path):</source>
        <translation>Gerät (Nummer oder /dev-Pfad):</translation>
    </message>
    <message>
        <source>Open a camera file</source>
        <translation>Kameradatei öffnen</translation>
    </message>
    <message>
        <source>Camera files (*.yaml *.yml);;All files (*)</source>
        <translation>Kameradateien (*.yaml *.yml);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Camera %1: for inputs without their own camera, from the next input opened</source>
        <translation>Kamera %1: für Eingaben ohne eigene Kamera, ab der nächsten geöffneten Eingabe</translation>
    </message>
    <message>
        <source>Open a pipeline config</source>
        <translation>Pipeline-Konfiguration öffnen</translation>
    </message>
    <message>
        <source>Pipeline configs (*.yaml *.yml);;All files (*)</source>
        <translation>Pipeline-Konfigurationen (*.yaml *.yml);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Config %1 opened</source>
        <translation>Konfiguration %1 geöffnet</translation>
    </message>
    <message>
        <source>&amp;Open recording or image folder...</source>
        <translation>Aufnahme oder Bilderordner ö&amp;ffnen...</translation>
    </message>
    <message>
        <source>Open &amp;video...</source>
        <translation>&amp;Video öffnen...</translation>
    </message>
    <message>
        <source>Open &amp;camera...</source>
        <translation>&amp;Kamera öffnen...</translation>
    </message>
    <message>
        <source>Open the &amp;demo recording</source>
        <translation>&amp;Demo-Aufnahme öffnen</translation>
    </message>
    <message>
        <source>&amp;Recent inputs</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>Use camera &amp;file...</source>
        <translation>Kamera&amp;datei verwenden...</translation>
    </message>
    <message>
        <source>Open pipeline &amp;config...</source>
        <translation>Pipeline-&amp;Konfiguration öffnen...</translation>
    </message>
    <message>
        <source>&amp;Save pipeline config</source>
        <translation>Pipeline-Konfiguration &amp;speichern</translation>
    </message>
    <message>
        <source>Save pipeline config &amp;as...</source>
        <translation>Pipeline-Konfiguration speichern &amp;unter...</translation>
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
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Overlays</source>
        <translation>&amp;Einblendungen</translation>
    </message>
    <message>
        <source>Probabilities</source>
        <translation>Wahrscheinlichkeiten</translation>
    </message>
    <message>
        <source>Zoom to &amp;fit</source>
        <translation>&amp;Einpassen</translation>
    </message>
    <message>
        <source>&amp;Actual size (1:1)</source>
        <translation>&amp;Originalgröße (1:1)</translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation>Ver&amp;größern</translation>
    </message>
    <message>
        <source>Zoom o&amp;ut</source>
        <translation>Ver&amp;kleinern</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>&amp;Panels</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>&amp;Playback</source>
        <translation>&amp;Wiedergabe</translation>
    </message>
    <message>
        <source>Step &amp;back</source>
        <translation>Bild &amp;zurück</translation>
    </message>
    <message>
        <source>Step &amp;forward</source>
        <translation>Bild &amp;vor</translation>
    </message>
    <message>
        <source>&amp;Loop</source>
        <translation>&amp;Endlos</translation>
    </message>
    <message>
        <source>&amp;Record the camera</source>
        <translation>Kamera &amp;aufnehmen</translation>
    </message>
    <message>
        <source>Opening the demo recording...</source>
        <translation>Die Demo-Aufnahme wird geöffnet...</translation>
    </message>
    <message>
        <source>(none yet)</source>
        <translation>(noch keine)</translation>
    </message>
    <message>
        <source>default config</source>
        <translation>Standardkonfiguration</translation>
    </message>
    <message>
        <source>no input</source>
        <translation>keine Eingabe</translation>
    </message>
    <message>
        <source>Soccer Vision — %1 — %2%3</source>
        <translation>Soccer Vision — %1 — %2%3</translation>
    </message>
    <message>
        <source>no camera for %1x%2: a %3° pinhole stand-in</source>
        <translation>keine Kamera für %1x%2: ersatzweise eine Lochkamera mit %3°</translation>
    </message>
    <message>
        <source>no pose: image-space rules only</source>
        <translation>keine Pose: nur Regeln im Bildraum</translation>
    </message>
    <message>
        <source>frame refused: %1</source>
        <translation>Bild abgewiesen: %1</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>Save the pipeline config</source>
        <translation>Pipeline-Konfiguration speichern</translation>
    </message>
    <message>
        <source>Pipeline configs (*.yaml *.yml)</source>
        <translation>Pipeline-Konfigurationen (*.yaml *.yml)</translation>
    </message>
    <message>
        <source>Config saved to %1</source>
        <translation>Konfiguration gespeichert in %1</translation>
    </message>
    <message>
        <source>Unsaved config</source>
        <translation>Ungespeicherte Konfiguration</translation>
    </message>
    <message>
        <source>The pipeline config has unsaved changes. Save them first?</source>
        <translation>Die Pipeline-Konfiguration hat ungespeicherte Änderungen. Zuerst speichern?</translation>
    </message>
    <message>
        <source>&amp;Undo: %1</source>
        <translation>&amp;Rückgängig: %1</translation>
    </message>
    <message>
        <source>&amp;Redo: %1</source>
        <translation>&amp;Wiederherstellen: %1</translation>
    </message>
</context>
<context>
    <name>sv::widgets::ColoursPanel</name>
    <message>
        <source>slider</source>
        <translation>Schieberegler</translation>
    </message>
    <message>
        <source>Sample: %1 pixels of the class, %2 not of it.  Last change on this frame: %3 pixels added, %4 removed.</source>
        <translation>Stichprobe: %1 Pixel der Klasse, %2 nicht der Klasse.  Letzte Änderung in diesem Bild: %3 Pixel hinzugekommen, %4 entfernt.</translation>
    </message>
    <message>
        <source>fitted to the samples</source>
        <translation>an die Stichprobe angepasst</translation>
    </message>
    <message>
        <source>samples cleared</source>
        <translation>Stichprobe geleert</translation>
    </message>
    <message>
        <source>Field green</source>
        <translation>Feldgrün</translation>
    </message>
    <message>
        <source>White</source>
        <translation>Weiß</translation>
    </message>
    <message>
        <source>Black</source>
        <translation>Schwarz</translation>
    </message>
    <message>
        <source>Click the image to add the pixels around the click to this colour, drag a rectangle to add a region; hold Shift to mark pixels as not of this colour. Ctrl+Z takes a step back.</source>
        <translation>Klicken Sie ins Bild, um die Pixel um den Klick dieser Farbe hinzuzufügen, ziehen Sie ein Rechteck, um einen Bereich hinzuzufügen; mit gedrückter Umschalttaste markieren Sie Pixel als nicht von dieser Farbe. Strg+Z nimmt einen Schritt zurück.</translation>
    </message>
    <message>
        <source>Click radius:</source>
        <translation>Klickradius:</translation>
    </message>
    <message>
        <source>H min</source>
        <translation>H min</translation>
    </message>
    <message>
        <source>H max</source>
        <translation>H max</translation>
    </message>
    <message>
        <source>S min</source>
        <translation>S min</translation>
    </message>
    <message>
        <source>S max</source>
        <translation>S max</translation>
    </message>
    <message>
        <source>V min</source>
        <translation>V min</translation>
    </message>
    <message>
        <source>V max</source>
        <translation>V max</translation>
    </message>
    <message>
        <source>Lowest hue (0..179; a minimum above the maximum wraps around red)</source>
        <translation>Kleinster Farbton (0..179; ein Minimum über dem Maximum läuft über Rot herum)</translation>
    </message>
    <message>
        <source>Mask over the image</source>
        <translation>Maske über dem Bild</translation>
    </message>
    <message>
        <source>Highlight changes</source>
        <translation>Änderungen hervorheben</translation>
    </message>
    <message>
        <source>Pixels the last change added are drawn green, those it removed red</source>
        <translation>Von der letzten Änderung hinzugefügte Pixel erscheinen grün, entfernte rot</translation>
    </message>
    <message>
        <source>Opacity:</source>
        <translation>Deckkraft:</translation>
    </message>
    <message>
        <source>Fit to samples</source>
        <translation>An Stichprobe anpassen</translation>
    </message>
    <message>
        <source>Set the range from the collected samples alone</source>
        <translation>Den Bereich allein aus der gesammelten Stichprobe bestimmen</translation>
    </message>
    <message>
        <source>Clear samples</source>
        <translation>Stichprobe leeren</translation>
    </message>
    <message>
        <source>Suggest field green</source>
        <translation>Feldgrün vorschlagen</translation>
    </message>
    <message>
        <source>Find the dominant green below the horizon in this frame</source>
        <translation>Das vorherrschende Grün unter dem Horizont in diesem Bild finden</translation>
    </message>
    <message>
        <source>Apply suggestion</source>
        <translation>Vorschlag übernehmen</translation>
    </message>
    <message>
        <source>Hue</source>
        <translation>Farbton</translation>
    </message>
    <message>
        <source>Saturation</source>
        <translation>Sättigung</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>H</source>
        <translation>H</translation>
    </message>
    <message>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <source>Suggested: H %1..%2, S %3..%4, V %5..%6 (dominant hue %7; holds %8 % of the pixels below the horizon)</source>
        <translation>Vorschlag: H %1..%2, S %3..%4, V %5..%6 (vorherrschender Farbton %7; enthält %8 % der Pixel unter dem Horizont)</translation>
    </message>
    <message>
        <source>marked not of the class at %1, %2</source>
        <translation>bei %1, %2 als nicht der Klasse markiert</translation>
    </message>
    <message>
        <source>sample added at %1, %2</source>
        <translation>Stichprobe bei %1, %2 hinzugefügt</translation>
    </message>
    <message>
        <source>region marked not of the class (%1 x %2 px)</source>
        <translation>Bereich als nicht der Klasse markiert (%1 x %2 px)</translation>
    </message>
    <message>
        <source>region added (%1 x %2 px)</source>
        <translation>Bereich hinzugefügt (%1 x %2 px)</translation>
    </message>
    <message>
        <source>No green found in this frame to suggest.</source>
        <translation>In diesem Bild wurde kein Grün gefunden, das sich vorschlagen ließe.</translation>
    </message>
    <message>
        <source>suggestion applied</source>
        <translation>Vorschlag übernommen</translation>
    </message>
    <message>
        <source>Colours</source>
        <translation>Farben</translation>
    </message>
    <message>
        <source>Ball</source>
        <translation>Ball</translation>
    </message>
    <message>
        <source>The ball&apos;s main colour, whose outlines give the ball candidates (white; a venue with coloured balls sets its colour)</source>
        <translation>Die Hauptfarbe des Balls, deren Umrisse die Ballkandidaten liefern (Weiß; ein Austragungsort mit farbigen Bällen legt seine Farbe fest)</translation>
    </message>
</context>
<context>
    <name>sv::widgets::ConfigDocument</name>
    <message>
        <source>Set %1</source>
        <translation>%1 gesetzt</translation>
    </message>
    <message>
        <source>Reset %1</source>
        <translation>%1 zurückgesetzt</translation>
    </message>
    <message>
        <source>Reset every parameter</source>
        <translation>Alle Parameter zurückgesetzt</translation>
    </message>
    <message>
        <source>no file name given</source>
        <translation>kein Dateiname angegeben</translation>
    </message>
    <message>
        <source>%1: cannot write (%2)</source>
        <translation>%1: kann nicht geschrieben werden (%2)</translation>
    </message>
</context>
<context>
    <name>sv::widgets::CorrespondenceModel</name>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>Imported: the point in the robot&apos;s ego frame (its pose on the field is not known)</source>
        <translation>Importiert: der Punkt im Ego-Koordinatensystem des Roboters (seine Pose auf dem Feld ist nicht bekannt)</translation>
    </message>
    <message>
        <source>Distance from the clicked pixel to the field point projected with the result&apos;s offsets, px</source>
        <translation>Abstand vom angeklickten Pixel zum Feldpunkt, projiziert mit den Versätzen des Ergebnisses, px</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Frame</source>
        <translation>Bild</translation>
    </message>
    <message>
        <source>Pixel (u, v)</source>
        <translation>Pixel (u, v)</translation>
    </message>
    <message>
        <source>Field point (x, y) m</source>
        <translation>Feldpunkt (x, y) m</translation>
    </message>
    <message>
        <source>Residual px</source>
        <translation>Residuum px</translation>
    </message>
</context>
<context>
    <name>sv::widgets::DetectionsModel</name>
    <message>
        <source>horizon</source>
        <translation>Horizont</translation>
    </message>
    <message>
        <source>field boundary</source>
        <translation>Feldgrenze</translation>
    </message>
    <message>
        <source>ball</source>
        <translation>Ball</translation>
    </message>
    <message>
        <source>field line</source>
        <translation>Feldlinie</translation>
    </message>
    <message>
        <source>centre circle</source>
        <translation>Mittelkreis</translation>
    </message>
    <message>
        <source>goal post</source>
        <translation>Torpfosten</translation>
    </message>
    <message>
        <source>obstacle</source>
        <translation>Hindernis</translation>
    </message>
    <message>
        <source>Detection</source>
        <translation>Detektion</translation>
    </message>
    <message>
        <source>Image (px)</source>
        <translation>Bild (px)</translation>
    </message>
    <message>
        <source>Ground (m)</source>
        <translation>Boden (m)</translation>
    </message>
    <message>
        <source>Probability</source>
        <translation>Wahrscheinlichkeit</translation>
    </message>
</context>
<context>
    <name>sv::widgets::DisplayController</name>
    <message>
        <source>Camera image</source>
        <translation>Kamerabild</translation>
    </message>
    <message>
        <source>Undistorted</source>
        <translation>Entzerrt</translation>
    </message>
    <message>
        <source>Green mask</source>
        <translation>Grün-Maske</translation>
    </message>
    <message>
        <source>White mask</source>
        <translation>Weiß-Maske</translation>
    </message>
    <message>
        <source>Black mask</source>
        <translation>Schwarz-Maske</translation>
    </message>
    <message>
        <source>Edge image</source>
        <translation>Kantenbild</translation>
    </message>
    <message>
        <source>No edge image: the line stage runs only on frames with a camera pose.</source>
        <translation>Kein Kantenbild: die Linienerkennung läuft nur auf Bildern mit Kamerapose.</translation>
    </message>
    <message>
        <source>Nothing to show for this frame.</source>
        <translation>Für dieses Bild gibt es nichts zu zeigen.</translation>
    </message>
    <message>
        <source>u %1  v %2  |  BGR %3 %4 %5  |  HSV %6 %7 %8</source>
        <translation>u %1  v %2  |  BGR %3 %4 %5  |  HSV %6 %7 %8</translation>
    </message>
    <message>
        <source>  |  ground %1, %2 m</source>
        <translation>  |  Boden %1, %2 m</translation>
    </message>
</context>
<context>
    <name>sv::widgets::ImageView</name>
    <message>
        <source>No image</source>
        <translation>Kein Bild</translation>
    </message>
</context>
<context>
    <name>sv::widgets::IntrinsicsController</name>
    <message>
        <source>Not a valid board: %1</source>
        <translation>Kein gültiges Kalibriermuster: %1</translation>
    </message>
    <message>
        <source>board changed to %1</source>
        <translation>Kalibriermuster auf %1 geändert</translation>
    </message>
    <message numerus="yes">
        <source>%n view(s) deleted</source>
        <translation>
            <numerusform>%n Ansicht gelöscht</numerusform>
            <numerusform>%n Ansichten gelöscht</numerusform>
        </translation>
    </message>
    <message>
        <source>all views deleted</source>
        <translation>alle Ansichten gelöscht</translation>
    </message>
    <message>
        <source>%1 is not a folder</source>
        <translation>%1 ist kein Ordner</translation>
    </message>
    <message>
        <source>No images in %1</source>
        <translation>Keine Bilder in %1</translation>
    </message>
    <message>
        <source>Images are being loaded already</source>
        <translation>Es werden bereits Bilder geladen</translation>
    </message>
    <message>
        <source>No images given</source>
        <translation>Keine Bilder angegeben</translation>
    </message>
    <message>
        <source>Loading the images failed: %1</source>
        <translation>Das Laden der Bilder ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Loading cancelled; no view was added.</source>
        <translation>Laden abgebrochen; es wurde keine Ansicht hinzugefügt.</translation>
    </message>
    <message>
        <source>The board changed while the images were loaded; load them again.</source>
        <translation>Das Kalibriermuster hat sich beim Laden der Bilder geändert; laden Sie sie erneut.</translation>
    </message>
    <message numerus="yes">
        <source>%n view(s) loaded</source>
        <translation>
            <numerusform>%n Ansicht geladen</numerusform>
            <numerusform>%n Ansichten geladen</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 of %2 images show the board: %3 views added.</source>
        <translation>%1 von %2 Bildern zeigen das Kalibriermuster: %3 Ansichten hinzugefügt.</translation>
    </message>
    <message>
        <source>Not used: %1</source>
        <translation>Nicht verwendet: %1</translation>
    </message>
    <message>
        <source>No live view</source>
        <translation>Keine Live-Ansicht</translation>
    </message>
    <message>
        <source>No frame to capture: open a camera, a recording or a folder of images.</source>
        <translation>Kein Bild zum Erfassen: öffnen Sie eine Kamera, eine Aufnahme oder einen Bilderordner.</translation>
    </message>
    <message>
        <source>No %1 board in this frame: %2</source>
        <translation>Kein Kalibriermuster %1 in diesem Bild: %2</translation>
    </message>
    <message>
        <source>The board changed; capture again.</source>
        <translation>Das Kalibriermuster hat sich geändert; erfassen Sie erneut.</translation>
    </message>
    <message>
        <source>This frame is %1x%2 px, the captured views %3x%4: one calibration is of one image size.</source>
        <translation>Dieses Bild hat %1x%2 px, die erfassten Ansichten %3x%4: eine Kalibrierung gilt für genau eine Bildgröße.</translation>
    </message>
    <message>
        <source>view captured</source>
        <translation>Ansicht erfasst</translation>
    </message>
    <message>
        <source>Hold the board in front of the camera and capture views (C), or open a folder of images.</source>
        <translation>Halten Sie das Kalibriermuster vor die Kamera und erfassen Sie Ansichten (C), oder öffnen Sie einen Bilderordner.</translation>
    </message>
    <message>
        <source>top-left corner</source>
        <translation>oben links</translation>
    </message>
    <message>
        <source>top edge</source>
        <translation>am oberen Rand</translation>
    </message>
    <message>
        <source>top-right corner</source>
        <translation>oben rechts</translation>
    </message>
    <message>
        <source>left edge</source>
        <translation>am linken Rand</translation>
    </message>
    <message>
        <source>centre</source>
        <translation>in der Mitte</translation>
    </message>
    <message>
        <source>right edge</source>
        <translation>am rechten Rand</translation>
    </message>
    <message>
        <source>bottom-left corner</source>
        <translation>unten links</translation>
    </message>
    <message>
        <source>bottom edge</source>
        <translation>am unteren Rand</translation>
    </message>
    <message>
        <source>bottom-right corner</source>
        <translation>unten rechts</translation>
    </message>
    <message>
        <source>The %1 of the image has no corner yet: hold the board there.</source>
        <translation>Der Bildbereich %1 hat noch keine Ecke: halten Sie das Muster dorthin.</translation>
    </message>
    <message>
        <source>Move the board further to the left and right.</source>
        <translation>Bewegen Sie das Muster weiter nach links und rechts.</translation>
    </message>
    <message>
        <source>Move the board further up and down.</source>
        <translation>Bewegen Sie das Muster weiter nach oben und unten.</translation>
    </message>
    <message>
        <source>Bring the board closer to the camera, and hold it farther away.</source>
        <translation>Bringen Sie das Muster näher an die Kamera, und halten Sie es weiter entfernt.</translation>
    </message>
    <message>
        <source>Tilt the board more, to the sides and up and down.</source>
        <translation>Kippen Sie das Muster stärker, zu den Seiten und nach oben und unten.</translation>
    </message>
    <message>
        <source>Capture at least %1 views to calibrate.</source>
        <translation>Erfassen Sie mindestens %1 Ansichten, um zu kalibrieren.</translation>
    </message>
    <message>
        <source>The views cover the image well: calibrate.</source>
        <translation>Die Ansichten decken das Bild gut ab: kalibrieren Sie.</translation>
    </message>
    <message>
        <source>A calibration is running</source>
        <translation>Es läuft bereits eine Kalibrierung</translation>
    </message>
    <message>
        <source>Capture at least %1 views first (%2 now)</source>
        <translation>Erfassen Sie zuerst mindestens %1 Ansichten (jetzt %2)</translation>
    </message>
    <message>
        <source>The options are not valid: %1</source>
        <translation>Die Optionen sind ungültig: %1</translation>
    </message>
    <message>
        <source>The calibration failed: %1</source>
        <translation>Die Kalibrierung ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>The calibration did not run</source>
        <translation>Die Kalibrierung wurde nicht ausgeführt</translation>
    </message>
    <message>
        <source>Calibration cancelled; the previous result is kept.</source>
        <translation>Kalibrierung abgebrochen; das bisherige Ergebnis bleibt erhalten.</translation>
    </message>
    <message>
        <source>The views do not determine %1: their standard deviations are as large as they are.</source>
        <translation>Die Ansichten bestimmen %1 nicht: die Standardabweichungen sind so groß wie die Werte selbst.</translation>
    </message>
    <message>
        <source>The simpler %1 model fits these views about as well (RMS %2 px): calibrate with it.</source>
        <translation>Das einfachere Modell %1 passt etwa ebenso gut zu diesen Ansichten (RMS %2 px): kalibrieren Sie damit.</translation>
    </message>
    <message>
        <source>Add views with the board tilted and near the image&apos;s edges and corners.</source>
        <translation>Fügen Sie Ansichten mit gekipptem Muster nahe den Rändern und Ecken des Bildes hinzu.</translation>
    </message>
    <message>
        <source>The standard deviations could not be computed (a singular solve).</source>
        <translation>Die Standardabweichungen konnten nicht berechnet werden (singuläres Gleichungssystem).</translation>
    </message>
    <message>
        <source>%1 was not used: %2</source>
        <translation>%1 wurde nicht verwendet: %2</translation>
    </message>
    <message>
        <source>rational</source>
        <translation>rational</translation>
    </message>
    <message>
        <source>plumb_bob</source>
        <translation>plumb_bob</translation>
    </message>
    <message>
        <source>fisheye</source>
        <translation>fisheye</translation>
    </message>
    <message>
        <source>Calibrate first</source>
        <translation>Zuerst kalibrieren</translation>
    </message>
</context>
<context>
    <name>sv::widgets::IntrinsicsPanel</name>
    <message>
        <source>Open a folder of board images</source>
        <translation>Ordner mit Bildern des Kalibriermusters öffnen</translation>
    </message>
    <message>
        <source>Save the camera file</source>
        <translation>Kameradatei speichern</translation>
    </message>
    <message>
        <source>Camera files (*.yaml *.yml)</source>
        <translation>Kameradateien (*.yaml *.yml)</translation>
    </message>
    <message>
        <source>Export ROS camera_info</source>
        <translation>ROS camera_info exportieren</translation>
    </message>
    <message>
        <source>ROS camera_info (*.yaml)</source>
        <translation>ROS camera_info (*.yaml)</translation>
    </message>
    <message>
        <source>Detecting: %1</source>
        <translation>Erkennung: %1</translation>
    </message>
    <message>
        <source>Calibrating...</source>
        <translation>Kalibrierung läuft...</translation>
    </message>
    <message>
        <source>Views come from the live image (C or Capture takes one) or from a folder of images.</source>
        <translation>Ansichten stammen aus dem Live-Bild (C oder Erfassen nimmt eine auf) oder aus einem Bilderordner.</translation>
    </message>
    <message>
        <source>Input: %1</source>
        <translation>Eingabe: %1</translation>
    </message>
    <message>
        <source>No input open</source>
        <translation>Keine Eingabe geöffnet</translation>
    </message>
    <message>
        <source>Open images...</source>
        <translation>Bilder öffnen...</translation>
    </message>
    <message>
        <source>A folder of images of the board: shown in the image view, every image with the board becomes a view</source>
        <translation>Ein Ordner mit Bildern des Kalibriermusters: wird in der Bildansicht gezeigt, jedes Bild mit dem Muster wird zu einer Ansicht</translation>
    </message>
    <message>
        <source>Find the board in the live image</source>
        <translation>Das Kalibriermuster im Live-Bild suchen</translation>
    </message>
    <message>
        <source>Board:</source>
        <translation>Muster:</translation>
    </message>
    <message>
        <source>Chessboard (inner corners)</source>
        <translation>Schachbrett (innere Ecken)</translation>
    </message>
    <message>
        <source>Circle grid (circles)</source>
        <translation>Kreisraster (Kreise)</translation>
    </message>
    <message>
        <source>Asymmetric circle grid (circles)</source>
        <translation>Asymmetrisches Kreisraster (Kreise)</translation>
    </message>
    <message>
        <source>ChArUco (squares)</source>
        <translation>ChArUco (Felder)</translation>
    </message>
    <message>
        <source>Size:</source>
        <translation>Größe:</translation>
    </message>
    <message>
        <source>Across: inner corners (chessboard), circles per row, or squares (ChArUco)</source>
        <translation>Waagerecht: innere Ecken (Schachbrett), Kreise pro Reihe oder Felder (ChArUco)</translation>
    </message>
    <message>
        <source>Down: inner corners (chessboard), rows of circles, or squares (ChArUco)</source>
        <translation>Senkrecht: innere Ecken (Schachbrett), Kreisreihen oder Felder (ChArUco)</translation>
    </message>
    <message>
        <source>Square:</source>
        <translation>Feld:</translation>
    </message>
    <message>
        <source>The side of one square as printed (circle grids: the spacing)</source>
        <translation>Die Seitenlänge eines Feldes im Ausdruck (Kreisraster: der Abstand)</translation>
    </message>
    <message>
        <source>Marker:</source>
        <translation>Marker:</translation>
    </message>
    <message>
        <source>ChArUco: the side of one marker as printed</source>
        <translation>ChArUco: die Seitenlänge eines Markers im Ausdruck</translation>
    </message>
    <message>
        <source>ChArUco: the markers&apos; ArUco dictionary</source>
        <translation>ChArUco: das ArUco-Wörterbuch der Marker</translation>
    </message>
    <message>
        <source>Capture (C)</source>
        <translation>Erfassen (C)</translation>
    </message>
    <message>
        <source>Take the live image&apos;s board as a view</source>
        <translation>Das Kalibriermuster des Live-Bildes als Ansicht übernehmen</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Delete the selected views (Del); after a calibration, calibrate again without them</source>
        <translation>Die ausgewählten Ansichten löschen (Del); nach einer Kalibrierung ohne sie erneut kalibrieren</translation>
    </message>
    <message>
        <source>Delete all</source>
        <translation>Alle löschen</translation>
    </message>
    <message>
        <source>Coverage: corners seen per part of the image (red: none yet)</source>
        <translation>Abdeckung: gesehene Ecken je Bildbereich (rot: noch keine)</translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>Skew</source>
        <translation>Schräge</translation>
    </message>
    <message>
        <source>How far across the image the board has been moved</source>
        <translation>Wie weit das Muster waagerecht durch das Bild bewegt wurde</translation>
    </message>
    <message>
        <source>How far up and down the board has been moved</source>
        <translation>Wie weit das Muster nach oben und unten bewegt wurde</translation>
    </message>
    <message>
        <source>How near and far the board has been held</source>
        <translation>Wie nah und wie fern das Muster gehalten wurde</translation>
    </message>
    <message>
        <source>How far the board has been tilted</source>
        <translation>Wie stark das Muster gekippt wurde</translation>
    </message>
    <message>
        <source>Model:</source>
        <translation>Modell:</translation>
    </message>
    <message>
        <source>rational (k1..k6, p1, p2)</source>
        <translation>rational (k1..k6, p1, p2)</translation>
    </message>
    <message>
        <source>plumb_bob (k1, k2, p1, p2, k3)</source>
        <translation>plumb_bob (k1, k2, p1, p2, k3)</translation>
    </message>
    <message>
        <source>fisheye (k1..k4)</source>
        <translation>fisheye (k1..k4)</translation>
    </message>
    <message>
        <source>Fixed aspect ratio</source>
        <translation>Festes Seitenverhältnis</translation>
    </message>
    <message>
        <source>Keep fx = fy</source>
        <translation>fx = fy festhalten</translation>
    </message>
    <message>
        <source>No tangential distortion</source>
        <translation>Keine tangentiale Verzeichnung</translation>
    </message>
    <message>
        <source>Hold p1 = p2 = 0</source>
        <translation>p1 = p2 = 0 festhalten</translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>Kalibrieren</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>± std dev</source>
        <translation>± Std.-Abw.</translation>
    </message>
    <message>
        <source>Reprojection error per view (click a bar to select the view, Del drops it and calibrates again)</source>
        <translation>Rückprojektionsfehler je Ansicht (Klick auf einen Balken wählt die Ansicht aus, Del entfernt sie und kalibriert erneut)</translation>
    </message>
    <message>
        <source>RMS px</source>
        <translation>RMS px</translation>
    </message>
    <message>
        <source>Save camera file...</source>
        <translation>Kameradatei speichern...</translation>
    </message>
    <message>
        <source>Write the camera file (OpenCV YAML); the live pipeline uses the new camera at once</source>
        <translation>Die Kameradatei schreiben (OpenCV-YAML); die Live-Pipeline verwendet die neue Kamera sofort</translation>
    </message>
    <message>
        <source>Export ROS camera_info...</source>
        <translation>ROS camera_info exportieren...</translation>
    </message>
    <message>
        <source>Show the image undistorted</source>
        <translation>Das Bild entzerrt zeigen</translation>
    </message>
    <message>
        <source>Folder: %1</source>
        <translation>Ordner: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n view(s) captured</source>
        <translation>
            <numerusform>%n Ansicht erfasst</numerusform>
            <numerusform>%n Ansichten erfasst</numerusform>
        </translation>
    </message>
    <message>
        <source>Delete the views to change the board</source>
        <translation>Löschen Sie die Ansichten, um das Kalibriermuster zu ändern</translation>
    </message>
    <message>
        <source>Board found: %1 points (%2 ms)</source>
        <translation>Kalibriermuster gefunden: %1 Punkte (%2 ms)</translation>
    </message>
    <message>
        <source>No board in the live image: %1</source>
        <translation>Kein Kalibriermuster im Live-Bild: %1</translation>
    </message>
    <message>
        <source>Calibrated in %1 s.</source>
        <translation>Kalibriert in %1 s.</translation>
    </message>
    <message>
        <source>Not calibrated yet.</source>
        <translation>Noch nicht kalibriert.</translation>
    </message>
    <message>
        <source>RMS reprojection error %1 px over %2 views (%3 model, %4x%5 px)</source>
        <translation>RMS-Rückprojektionsfehler %1 px über %2 Ansichten (Modell %3, %4x%5 px)</translation>
    </message>
    <message>
        <source>fixed</source>
        <translation>fest</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>Against the camera file loaded: largest difference %1 px, mean %2 px over the whole image</source>
        <translation>Gegenüber der geladenen Kameradatei: größte Abweichung %1 px, im Mittel %2 px über das ganze Bild</translation>
    </message>
    <message>
        <source>No camera file of this image size is loaded to compare with.</source>
        <translation>Zum Vergleich ist keine Kameradatei dieser Bildgröße geladen.</translation>
    </message>
    <message>
        <source>Camera file saved to %1; the live pipeline uses it now.</source>
        <translation>Kameradatei gespeichert in %1; die Live-Pipeline verwendet sie jetzt.</translation>
    </message>
    <message>
        <source>ROS camera_info written to %1</source>
        <translation>ROS camera_info geschrieben nach %1</translation>
    </message>
    <message>
        <source>Intrinsics</source>
        <translation>Intrinsik</translation>
    </message>
    <message>
        <source>Auto-capture</source>
        <translation>Automatisch erfassen</translation>
    </message>
    <message>
        <source>Take a view by itself when the board has been held still and the view adds coverage or a new pose</source>
        <translation>Eine Ansicht selbst erfassen, wenn das Muster still gehalten wurde und die Ansicht Abdeckung oder eine neue Lage hinzufügt</translation>
    </message>
    <message>
        <source>Show the projection uncertainty over the image</source>
        <translation>Die Projektionsunsicherheit über dem Bild zeigen</translation>
    </message>
    <message>
        <source>How far the calibration&apos;s projection may be off across the image (the worst direction&apos;s standard deviation, from the solve&apos;s covariance): hold the board where it is red</source>
        <translation>Wie weit die Projektion der Kalibrierung im Bild danebenliegen kann (die Standardabweichung der ungünstigsten Richtung, aus der Kovarianz der Lösung): halten Sie das Muster dorthin, wo es rot ist</translation>
    </message>
    <message>
        <source>Show the residuals of all views over the image (arrows, %1x)</source>
        <translation>Die Residuen aller Ansichten über dem Bild zeigen (Pfeile, %1x)</translation>
    </message>
    <message>
        <source>From each measured corner towards where the calibration projects it, enlarged</source>
        <translation>Von jeder gemessenen Ecke dorthin, wohin die Kalibrierung sie projiziert, vergrößert</translation>
    </message>
    <message>
        <source>Calibrate to see the projection uncertainty.</source>
        <translation>Kalibrieren Sie, um die Projektionsunsicherheit zu sehen.</translation>
    </message>
    <message>
        <source>The projection uncertainty could not be computed (a singular solve).</source>
        <translation>Die Projektionsunsicherheit ließ sich nicht berechnen (eine singuläre Lösung).</translation>
    </message>
    <message>
        <source>Projection uncertainty: blue 0 px to red %1 px and more (largest %2 px, mean %3 px)</source>
        <translation>Projektionsunsicherheit: blau 0 px bis rot %1 px und mehr (größte %2 px, Mittel %3 px)</translation>
    </message>
    <message>
        <source>Projection uncertainty: 0 to %1 px</source>
        <translation>Projektionsunsicherheit: 0 bis %1 px</translation>
    </message>
    <message>
        <source>Auto-capture: waiting for the board.</source>
        <translation>Automatisch erfassen: warte auf das Muster.</translation>
    </message>
    <message>
        <source>Auto-capture: hold the board still (%1 of %2 detections still).</source>
        <translation>Automatisch erfassen: halten Sie das Muster still (%1 von %2 Erkennungen still).</translation>
    </message>
    <message>
        <source>Auto-capture: this pose is captured already; move the board to a new place or tilt it.</source>
        <translation>Automatisch erfassen: diese Lage ist schon erfasst; bewegen Sie das Muster an eine neue Stelle oder kippen Sie es.</translation>
    </message>
    <message>
        <source>Auto-capture: view taken.</source>
        <translation>Automatisch erfassen: Ansicht erfasst.</translation>
    </message>
</context>
<context>
    <name>sv::widgets::KinematicsController</name>
    <message>
        <source>Centre mark</source>
        <translation>Anstoßpunkt</translation>
    </message>
    <message>
        <source>Penalty mark</source>
        <translation>Strafstoßpunkt</translation>
    </message>
    <message>
        <source>Corner</source>
        <translation>Ecke</translation>
    </message>
    <message>
        <source>Goal area corner</source>
        <translation>Torraumecke</translation>
    </message>
    <message>
        <source>Goal area meets goal line</source>
        <translation>Torraum trifft Torlinie</translation>
    </message>
    <message>
        <source>Halfway line meets touch line</source>
        <translation>Mittellinie trifft Seitenlinie</translation>
    </message>
    <message>
        <source>Centre circle crosses halfway line</source>
        <translation>Mittelkreis schneidet Mittellinie</translation>
    </message>
    <message>
        <source>Goal post base</source>
        <translation>Torpfostenfuß</translation>
    </message>
    <message>
        <source>, own half</source>
        <translation>, eigene Hälfte</translation>
    </message>
    <message>
        <source>, opponent half</source>
        <translation>, gegnerische Hälfte</translation>
    </message>
    <message>
        <source>, left</source>
        <translation>, links</translation>
    </message>
    <message>
        <source>, right</source>
        <translation>, rechts</translation>
    </message>
    <message>
        <source>This frame has no calibrated camera: open the camera file first.</source>
        <translation>Dieses Bild hat keine kalibrierte Kamera: öffnen Sie zuerst die Kameradatei.</translation>
    </message>
    <message>
        <source>This frame has no kinematics (head angles, IMU), so its clicks cannot calibrate the offsets.</source>
        <translation>Dieses Bild hat keine Kinematik (Kopfwinkel, IMU), daher können seine Klicks die Versätze nicht kalibrieren.</translation>
    </message>
    <message>
        <source>This frame&apos;s camera (%1x%2) is not the one of the other correspondences (%3x%4).</source>
        <translation>Die Kamera dieses Bildes (%1x%2) ist nicht die der anderen Korrespondenzen (%3x%4).</translation>
    </message>
    <message>
        <source>add %1</source>
        <translation>%1 hinzufügen</translation>
    </message>
    <message>
        <source>delete %1</source>
        <translation>%1 löschen</translation>
    </message>
    <message numerus="yes">
        <source>delete %n correspondences</source>
        <translation>
            <numerusform>%n Korrespondenz löschen</numerusform>
            <numerusform>%n Korrespondenzen löschen</numerusform>
        </translation>
    </message>
    <message>
        <source>edit %1</source>
        <translation>%1 bearbeiten</translation>
    </message>
    <message>
        <source>clear the correspondences</source>
        <translation>die Korrespondenzen löschen</translation>
    </message>
    <message>
        <source>A solve is running.</source>
        <translation>Es läuft bereits eine Berechnung.</translation>
    </message>
    <message>
        <source>No correspondences yet: click a point in the image, then its place on the field.</source>
        <translation>Noch keine Korrespondenzen: klicken Sie auf einen Punkt im Bild, dann auf seine Stelle auf dem Feld.</translation>
    </message>
    <message>
        <source>The solver options are not valid: %1</source>
        <translation>Die Optionen des Lösers sind ungültig: %1</translation>
    </message>
    <message>
        <source>Calibration from field lines needs a recording with the robot&apos;s pose on the field.</source>
        <translation>Die Kalibrierung anhand der Feldlinien braucht eine Aufnahme mit der Pose des Roboters auf dem Feld.</translation>
    </message>
    <message>
        <source>The solve stopped with an error: %1</source>
        <translation>Die Berechnung wurde mit einem Fehler beendet: %1</translation>
    </message>
    <message>
        <source>The solve failed: %1</source>
        <translation>Die Berechnung ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message>
        <source>The calibration from field lines failed: %1</source>
        <translation>Die Kalibrierung anhand der Feldlinien ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>before: start offsets</source>
        <translation>vorher: Startversätze</translation>
    </message>
    <message>
        <source>after: solved from the clicks</source>
        <translation>nachher: aus den Klicks berechnet</translation>
    </message>
    <message>
        <source>after: solved from the field lines</source>
        <translation>nachher: aus den Feldlinien berechnet</translation>
    </message>
    <message>
        <source>%1: sample %2 gives T_torso_camera instead of head angles; the panel keeps head angles, so it cannot import it.</source>
        <translation>%1: Messung %2 liefert T_torso_camera statt Kopfwinkeln; das Panel arbeitet mit Kopfwinkeln und kann sie daher nicht importieren.</translation>
    </message>
    <message>
        <source>import %1</source>
        <translation>%1 importieren</translation>
    </message>
    <message>
        <source>Nothing to export yet.</source>
        <translation>Noch nichts zu exportieren.</translation>
    </message>
</context>
<context>
    <name>sv::widgets::KinematicsPanel</name>
    <message>
        <source>Centre mark, facing the opponent goal</source>
        <translation>Anstoßpunkt, Blick zum gegnerischen Tor</translation>
    </message>
    <message>
        <source>Centre mark, facing the own goal</source>
        <translation>Anstoßpunkt, Blick zum eigenen Tor</translation>
    </message>
    <message>
        <source>Penalty mark, facing the opponent goal</source>
        <translation>Strafstoßpunkt, Blick zum gegnerischen Tor</translation>
    </message>
    <message>
        <source>Own penalty mark, facing the own goal</source>
        <translation>Eigener Strafstoßpunkt, Blick zum eigenen Tor</translation>
    </message>
    <message>
        <source>Right touch line, facing the centre</source>
        <translation>Rechte Seitenlinie, Blick zur Mitte</translation>
    </message>
    <message>
        <source>Left touch line, facing the centre</source>
        <translation>Linke Seitenlinie, Blick zur Mitte</translation>
    </message>
    <message>
        <source>Solved.</source>
        <translation>Berechnet.</translation>
    </message>
    <message>
        <source>Click the point in the image first, then its place on the field.</source>
        <translation>Klicken Sie zuerst auf den Punkt im Bild, dann auf seine Stelle auf dem Feld.</translation>
    </message>
    <message>
        <source>Correspondence %1 added: %2</source>
        <translation>Korrespondenz %1 hinzugefügt: %2</translation>
    </message>
    <message>
        <source>Open a robot config</source>
        <translation>Roboterkonfiguration öffnen</translation>
    </message>
    <message>
        <source>Robot configs (*.yaml *.yml);;All files (*)</source>
        <translation>Roboterkonfigurationen (*.yaml *.yml);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Save the offsets into a robot config</source>
        <translation>Versätze in einer Roboterkonfiguration speichern</translation>
    </message>
    <message>
        <source>Robot configs (*.yaml *.yml)</source>
        <translation>Roboterkonfigurationen (*.yaml *.yml)</translation>
    </message>
    <message>
        <source>Offsets saved to %1</source>
        <translation>Versätze gespeichert in %1</translation>
    </message>
    <message>
        <source>Open a field file</source>
        <translation>Felddatei öffnen</translation>
    </message>
    <message>
        <source>Field files (*.yaml *.yml);;All files (*)</source>
        <translation>Felddateien (*.yaml *.yml);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>That correspondence has no frame to go to in this input.</source>
        <translation>Zu dieser Korrespondenz gibt es in dieser Eingabe kein Bild, zu dem gesprungen werden kann.</translation>
    </message>
    <message>
        <source>Import correspondences</source>
        <translation>Korrespondenzen importieren</translation>
    </message>
    <message>
        <source>Correspondence files (*.json);;All files (*)</source>
        <translation>Korrespondenzdateien (*.json);;Alle Dateien (*)</translation>
    </message>
    <message numerus="yes">
        <source>%n correspondences imported from %1</source>
        <translation>
            <numerusform>%n Korrespondenz aus %1 importiert</numerusform>
            <numerusform>%n Korrespondenzen aus %1 importiert</numerusform>
        </translation>
    </message>
    <message>
        <source>Export correspondences</source>
        <translation>Korrespondenzen exportieren</translation>
    </message>
    <message>
        <source>Correspondence files (*.json)</source>
        <translation>Korrespondenzdateien (*.json)</translation>
    </message>
    <message>
        <source>Correspondences exported to %1</source>
        <translation>Korrespondenzen exportiert nach %1</translation>
    </message>
    <message>
        <source>Cancel click</source>
        <translation>Klick abbrechen</translation>
    </message>
    <message>
        <source>Robot and field</source>
        <translation>Roboter und Feld</translation>
    </message>
    <message>
        <source>Robot config:</source>
        <translation>Roboterkonfiguration:</translation>
    </message>
    <message>
        <source>Open…</source>
        <translation>Öffnen…</translation>
    </message>
    <message>
        <source>Save offsets…</source>
        <translation>Versätze speichern…</translation>
    </message>
    <message>
        <source>Write the result&apos;s offsets (or the start offsets) into a robot config</source>
        <translation>Die Versätze des Ergebnisses (oder die Startversätze) in eine Roboterkonfiguration schreiben</translation>
    </message>
    <message>
        <source>Field:</source>
        <translation>Feld:</translation>
    </message>
    <message>
        <source>A field file with your venue&apos;s real dimensions (docs/formats.md)</source>
        <translation>Eine Felddatei mit den tatsächlichen Maßen Ihres Austragungsorts (docs/formats.md)</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <source>heading</source>
        <translation>Ausrichtung</translation>
    </message>
    <message>
        <source>The robot&apos;s position on the field, m (x towards the opponent goal, y to the left)</source>
        <translation>Die Position des Roboters auf dem Feld, m (x zum gegnerischen Tor, y nach links)</translation>
    </message>
    <message>
        <source>Place the robot at…</source>
        <translation>Roboter aufstellen…</translation>
    </message>
    <message>
        <source>Use the frame&apos;s pose</source>
        <translation>Pose des Bildes verwenden</translation>
    </message>
    <message>
        <source>Frames of recordings that know where the robot stood set the pose themselves</source>
        <translation>Bilder aus Aufnahmen, die wissen, wo der Roboter stand, setzen die Pose selbst</translation>
    </message>
    <message>
        <source>Zoom</source>
        <translation>Zoom</translation>
    </message>
    <message>
        <source>Snap</source>
        <translation>Einrasten</translation>
    </message>
    <message>
        <source>A field click snaps to the nearest feature within this distance</source>
        <translation>Ein Klick ins Feld rastet auf das nächste Merkmal innerhalb dieses Abstands ein</translation>
    </message>
    <message>
        <source>Correspondences</source>
        <translation>Korrespondenzen</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Go to frame</source>
        <translation>Zum Bild springen</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Leeren</translation>
    </message>
    <message>
        <source>Import…</source>
        <translation>Importieren…</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Exportieren…</translation>
    </message>
    <message>
        <source>Solve</source>
        <translation>Berechnen</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Methode</translation>
    </message>
    <message>
        <source>Hill-climbing (the paper&apos;s)</source>
        <translation>Hill-Climbing (wie im Paper)</translation>
    </message>
    <message>
        <source>Ceres (Levenberg–Marquardt)</source>
        <translation>Ceres (Levenberg–Marquardt)</translation>
    </message>
    <message>
        <source>Loss</source>
        <translation>Verlustfunktion</translation>
    </message>
    <message>
        <source>Squared</source>
        <translation>Quadratisch</translation>
    </message>
    <message>
        <source>Huber</source>
        <translation>Huber</translation>
    </message>
    <message>
        <source>Residuals above this count linearly, so one mis-click cannot drag the offsets</source>
        <translation>Residuen oberhalb dieses Werts zählen linear, sodass ein einzelner Fehlklick die Versätze nicht verziehen kann</translation>
    </message>
    <message>
        <source>Free:</source>
        <translation>Frei:</translation>
    </message>
    <message>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <source>roll</source>
        <translation>Rollen</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>Nicken</translation>
    </message>
    <message>
        <source>yaw</source>
        <translation>Gieren</translation>
    </message>
    <message>
        <source>focal scale</source>
        <translation>Brennweitenfaktor</translation>
    </message>
    <message>
        <source>Also solve for a common scale of the focal lengths (the lens&apos; focal length drifted)</source>
        <translation>Zusätzlich einen gemeinsamen Faktor der Brennweiten bestimmen (die Brennweite des Objektivs ist gedriftet)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>From field lines</source>
        <translation>Aus Feldlinien</translation>
    </message>
    <message>
        <source>Calibrate automatically from the field lines the pipeline finds in the recording&apos;s frames (calibrate-lines)</source>
        <translation>Automatisch anhand der Feldlinien kalibrieren, die die Pipeline in den Bildern der Aufnahme findet (calibrate-lines)</translation>
    </message>
    <message>
        <source>iteration</source>
        <translation>Iteration</translation>
    </message>
    <message>
        <source>RMS px</source>
        <translation>RMS px</translation>
    </message>
    <message>
        <source>Use as start</source>
        <translation>Als Start verwenden</translation>
    </message>
    <message>
        <source>Start the next solve from this result (and draw it as &apos;before&apos;)</source>
        <translation>Die nächste Berechnung von diesem Ergebnis aus starten (und es als &apos;vorher&apos; zeichnen)</translation>
    </message>
    <message>
        <source>Lines before</source>
        <translation>Linien vorher</translation>
    </message>
    <message>
        <source>Lines after</source>
        <translation>Linien nachher</translation>
    </message>
    <message>
        <source>Now click the point&apos;s true place on the field diagram (it snaps to the nearest line crossing, mark or post). A click in the magnifier moves the image point first.</source>
        <translation>Klicken Sie jetzt auf die wahre Stelle des Punkts im Felddiagramm (sie rastet auf die nächste Linienkreuzung, Markierung oder den nächsten Pfosten ein). Ein Klick in die Lupe verschiebt zuerst den Bildpunkt.</translation>
    </message>
    <message>
        <source>Click a point in the image whose place on the field you know (a line crossing, a mark, a post&apos;s foot), then that place on the field diagram. Ctrl+Z takes a step back.</source>
        <translation>Klicken Sie auf einen Punkt im Bild, dessen Stelle auf dem Feld Sie kennen (eine Linienkreuzung, eine Markierung, der Fuß eines Pfostens), dann auf diese Stelle im Felddiagramm. Ctrl+Z nimmt einen Schritt zurück.</translation>
    </message>
    <message>
        <source>Image point %1, %2 on frame %3.</source>
        <translation>Bildpunkt %1, %2 in Bild %3.</translation>
    </message>
    <message>
        <source>built-in (%1), zero offsets</source>
        <translation>eingebaut (%1), Versätze null</translation>
    </message>
    <message>
        <source>KidSize rules (%1 × %2 m)</source>
        <translation>KidSize-Regeln (%1 × %2 m)</translation>
    </message>
    <message>
        <source>%1 (%2 × %3 m)</source>
        <translation>%1 (%2 × %3 m)</translation>
    </message>
    <message>
        <source>Ceres</source>
        <translation>Ceres</translation>
    </message>
    <message>
        <source>Hill-climbing</source>
        <translation>Hill-Climbing</translation>
    </message>
    <message>
        <source>converged</source>
        <translation>konvergiert</translation>
    </message>
    <message>
        <source>stopped at the iteration limit</source>
        <translation>am Iterationslimit angehalten</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>fehlgeschlagen</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;: %2 after %3 iterations in %4 ms, from %5 of %6 correspondences.&lt;br&gt;</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;: %2 nach %3 Iterationen in %4 ms, aus %5 von %6 Korrespondenzen.&lt;br&gt;</translation>
    </message>
    <message>
        <source>RMS %1 px → %2 px</source>
        <translation>RMS %1 px → %2 px</translation>
    </message>
    <message>
        <source>skipped %1: %2</source>
        <translation>%1 übersprungen: %2</translation>
    </message>
    <message>
        <source>&lt;b&gt;From field lines&lt;/b&gt;: %1 frames, %2 of %3 segments matched to field lines; RMS %4 px → %5 px (point to line).</source>
        <translation>&lt;b&gt;Aus Feldlinien&lt;/b&gt;: %1 Bilder, %2 von %3 Segmenten Feldlinien zugeordnet; RMS %4 px → %5 px (Punkt zu Linie).</translation>
    </message>
    <message>
        <source> (held)</source>
        <translation> (festgehalten)</translation>
    </message>
    <message>
        <source>focal length scale %1 ± %2 (not saved with the offsets: it belongs in the camera file)</source>
        <translation>Brennweitenfaktor %1 ± %2 (nicht mit den Versätzen gespeichert: er gehört in die Kameradatei)</translation>
    </message>
    <message>
        <source>Worst: #%1 %2 (frame %3): %4 px</source>
        <translation>Schlechteste: #%1 %2 (Bild %3): %4 px</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>No result yet. Solve needs at least four correspondences, from several frames with different head poses.</source>
        <translation>Noch kein Ergebnis. Die Berechnung braucht mindestens vier Korrespondenzen aus mehreren Bildern mit unterschiedlichen Kopfposen.</translation>
    </message>
    <message>
        <source>The correspondences are not exported.</source>
        <translation>Die Korrespondenzen sind nicht exportiert.</translation>
    </message>
    <message>
        <source>The solved offsets are not saved into a robot config.</source>
        <translation>Die berechneten Versätze sind nicht in einer Roboterkonfiguration gespeichert.</translation>
    </message>
    <message>
        <source>Unsaved kinematic calibration</source>
        <translation>Ungespeicherte kinematische Kalibrierung</translation>
    </message>
    <message>
        <source>Save them first?</source>
        <translation>Zuerst speichern?</translation>
    </message>
    <message>
        <source>Kinematics</source>
        <translation>Kinematik</translation>
    </message>
</context>
<context>
    <name>sv::widgets::ParametersModel</name>
    <message>
        <source>%1 (%2 changed)</source>
        <translation>%1 (%2 geändert)</translation>
    </message>
    <message>
        <source>
range %1 .. %2</source>
        <translation>
Bereich %1 .. %2</translation>
    </message>
    <message>
        <source>%1: expected three numbers, e.g. [0.1, -0.2, 0.3]</source>
        <translation>%1: drei Zahlen erwartet, z. B. [0.1, -0.2, 0.3]</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Default</source>
        <translation>Standard</translation>
    </message>
    <message>
        <source>Meaning</source>
        <translation>Bedeutung</translation>
    </message>
</context>
<context>
    <name>sv::widgets::ParametersPanel</name>
    <message>
        <source>(built-in defaults, not saved)</source>
        <translation>(eingebaute Standardwerte, nicht gespeichert)</translation>
    </message>
    <message>
        <source>Config: %1%2  |  changed from the defaults: %3</source>
        <translation>Konfiguration: %1%2  |  vom Standard geändert: %3</translation>
    </message>
    <message>
        <source> (modified)</source>
        <translation> (geändert)</translation>
    </message>
    <message>
        <source>Filter parameters (key or meaning)</source>
        <translation>Parameter filtern (Schlüssel oder Bedeutung)</translation>
    </message>
    <message>
        <source>Reset selected</source>
        <translation>Auswahl zurücksetzen</translation>
    </message>
    <message>
        <source>Set the selected parameter back to its default</source>
        <translation>Den ausgewählten Parameter auf seinen Standardwert zurücksetzen</translation>
    </message>
    <message>
        <source>Reset all</source>
        <translation>Alle zurücksetzen</translation>
    </message>
    <message>
        <source>Set every parameter back to its default (one undo step)</source>
        <translation>Alle Parameter auf ihre Standardwerte zurücksetzen (ein Rückgängig-Schritt)</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
</context>
<context>
    <name>sv::widgets::PipelinePanel</name>
    <message>
        <source>Last frames:</source>
        <translation>Letzte Bilder:</translation>
    </message>
    <message>
        <source>Copy as CSV</source>
        <translation>Als CSV kopieren</translation>
    </message>
    <message>
        <source>Copy the table of stage times to the clipboard as CSV</source>
        <translation>Die Tabelle der Stufenzeiten als CSV in die Zwischenablage kopieren</translation>
    </message>
    <message>
        <source>Stage times</source>
        <translation>Stufenzeiten</translation>
    </message>
    <message>
        <source>Detections in this frame (select one to highlight it)</source>
        <translation>Detektionen in diesem Bild (zum Hervorheben eine auswählen)</translation>
    </message>
    <message>
        <source>frame</source>
        <translation>Bild</translation>
    </message>
    <message>
        <source>ms</source>
        <translation>ms</translation>
    </message>
    <message>
        <source>%1 frames/s</source>
        <translation>%1 Bilder/s</translation>
    </message>
    <message>
        <source>total</source>
        <translation>gesamt</translation>
    </message>
    <message>
        <source>Pipeline</source>
        <translation>Pipeline</translation>
    </message>
</context>
<context>
    <name>sv::widgets::SampleCollector</name>
    <message>
        <source>Wait for the training to finish (or cancel it) before opening another set.</source>
        <translation>Warten Sie, bis das Training beendet ist (oder brechen Sie es ab), bevor Sie einen anderen Stichprobensatz öffnen.</translation>
    </message>
    <message>
        <source>Open or create a sample set first.</source>
        <translation>Öffnen oder erstellen Sie zuerst einen Stichprobensatz.</translation>
    </message>
    <message>
        <source>The set cannot change while a model is trained on it.</source>
        <translation>Der Stichprobensatz kann nicht geändert werden, während ein Modell damit trainiert wird.</translation>
    </message>
    <message>
        <source>positive at %1, %2</source>
        <translation>Positivprobe bei %1, %2</translation>
    </message>
    <message>
        <source>negative</source>
        <translation>Negativprobe</translation>
    </message>
    <message>
        <source>%1 negatives</source>
        <translation>%1 Negativproben</translation>
    </message>
    <message>
        <source>%1 samples deleted</source>
        <translation>%1 Proben gelöscht</translation>
    </message>
    <message>
        <source>sample %1: no such sample</source>
        <translation>Probe %1: keine solche Probe</translation>
    </message>
    <message>
        <source>sample %1 relabelled</source>
        <translation>Klasse von Probe %1 geändert</translation>
    </message>
</context>
<context>
    <name>sv::widgets::SampleGridModel</name>
    <message>
        <source>Sample %1: %2%3
from %4, frame %5, box %6 x %7 at %8, %9</source>
        <translation>Probe %1: %2%3
aus %4, Bild %5, Rahmen %6 x %7 bei %8, %9</translation>
    </message>
    <message>
        <source>ball</source>
        <translation>Ball</translation>
    </message>
    <message>
        <source>not a ball</source>
        <translation>kein Ball</translation>
    </message>
    <message>
        <source> (augmented: %1 of %2)</source>
        <translation> (augmentiert: %1 von %2)</translation>
    </message>
</context>
<context>
    <name>sv::widgets::SamplesPanel</name>
    <message>
        <source>Open or create a sample set (an empty folder makes a new one)</source>
        <translation>Stichprobensatz öffnen oder erstellen (ein leerer Ordner ergibt einen neuen)</translation>
    </message>
    <message>
        <source>Save the ball model</source>
        <translation>Ballmodell speichern</translation>
    </message>
    <message>
        <source>Ball models (*.yaml)</source>
        <translation>Ballmodelle (*.yaml)</translation>
    </message>
    <message>
        <source>Ball model saved to %1</source>
        <translation>Ballmodell gespeichert in %1</translation>
    </message>
    <message>
        <source>Could not score the models on this recording: %1</source>
        <translation>Die Modelle konnten auf dieser Aufnahme nicht bewertet werden: %1</translation>
    </message>
    <message>
        <source>balls %1 of %2 found (%3 %), %4 false positives; robots&apos; false positives %5</source>
        <translation>Bälle: %1 von %2 gefunden (%3 %), %4 Fehlalarme; Fehlalarme auf Robotern: %5</translation>
    </message>
    <message>
        <source>On this recording (%1 frames):
new model: %2
previous model: %3</source>
        <translation>Auf dieser Aufnahme (%1 Bilder):
neues Modell: %2
bisheriges Modell: %3</translation>
    </message>
    <message>
        <source>Open or new set...</source>
        <translation>Stichprobensatz öffnen oder neu anlegen...</translation>
    </message>
    <message>
        <source>Drag a box around a ball: a positive (it becomes ten). Click a ball candidate (the circles): a positive; Shift+click: a negative. N: every other candidate in this frame is a negative.</source>
        <translation>Ziehen Sie einen Rahmen um einen Ball: eine Positivprobe (daraus werden zehn). Klicken Sie auf einen Ballkandidaten (die Kreise): eine Positivprobe; Shift+Klick: eine Negativprobe. N: alle übrigen Kandidaten in diesem Bild sind Negativproben.</translation>
    </message>
    <message>
        <source>The last positive and its nine rotated and mirrored versions:</source>
        <translation>Die letzte Positivprobe und ihre neun gedrehten und gespiegelten Varianten:</translation>
    </message>
    <message>
        <source>All samples</source>
        <translation>Alle Proben</translation>
    </message>
    <message>
        <source>Balls (with augmented)</source>
        <translation>Bälle (mit augmentierten)</translation>
    </message>
    <message>
        <source>Balls (originals)</source>
        <translation>Bälle (Originale)</translation>
    </message>
    <message>
        <source>Not balls</source>
        <translation>Keine Bälle</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Delete the selected samples (an original takes its augmented versions with it)</source>
        <translation>Die ausgewählten Proben löschen (ein Original nimmt seine augmentierten Varianten mit)</translation>
    </message>
    <message>
        <source>Relabel</source>
        <translation>Umklassifizieren</translation>
    </message>
    <message>
        <source>Turn the selected sample (or its original) from ball into not-ball or back</source>
        <translation>Die ausgewählte Probe (oder ihr Original) von Ball zu Nicht-Ball umstellen oder zurück</translation>
    </message>
    <message>
        <source>All other candidates in this frame are negatives (N)</source>
        <translation>Alle übrigen Kandidaten in diesem Bild sind Negativproben (N)</translation>
    </message>
    <message>
        <source>Weak classifiers:</source>
        <translation>Schwache Klassifikatoren:</translation>
    </message>
    <message>
        <source>Decision stumps over all cascade stages (the paper: 20)</source>
        <translation>Entscheidungsstümpfe über alle Kaskadenstufen (im Paper: 20)</translation>
    </message>
    <message>
        <source>Train</source>
        <translation>Trainieren</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Save model...</source>
        <translation>Modell speichern...</translation>
    </message>
    <message>
        <source>stage</source>
        <translation>Stufe</translation>
    </message>
    <message>
        <source>rate</source>
        <translation>Rate</translation>
    </message>
    <message>
        <source>No ball candidate here: drag a box around the ball to add it.</source>
        <translation>Hier ist kein Ballkandidat: ziehen Sie einen Rahmen um den Ball, um ihn hinzuzufügen.</translation>
    </message>
    <message>
        <source>%1 candidates added as negatives</source>
        <translation>%1 Kandidaten als Negativproben hinzugefügt</translation>
    </message>
    <message>
        <source>Sample set: %1</source>
        <translation>Stichprobensatz: %1</translation>
    </message>
    <message>
        <source>No sample set open: open a folder (an empty one starts a new set).</source>
        <translation>Kein Stichprobensatz geöffnet: öffnen Sie einen Ordner (ein leerer beginnt einen neuen Satz).</translation>
    </message>
    <message>
        <source>%1 balls (%2 originals, %3 augmented), %4 not balls</source>
        <translation>%1 Bälle (%2 Originale, %3 augmentiert), %4 keine Bälle</translation>
    </message>
    <message>
        <source>Training...</source>
        <translation>Training läuft...</translation>
    </message>
    <message>
        <source>Training cancelled; the pipeline keeps its model.</source>
        <translation>Training abgebrochen; die Pipeline behält ihr Modell.</translation>
    </message>
    <message>
        <source>Training failed: %1</source>
        <translation>Training fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Trained in %1 s on %2 balls and %3 not balls, %4 stages. Held out: %5 % of the balls found, %6 % of the rest taken for balls.</source>
        <translation>Trainiert in %1 s mit %2 Bällen und %3 Nicht-Bällen, %4 Stufen. Auf den zurückgehaltenen Daten: %5 % der Bälle gefunden, %6 % des Rests für Bälle gehalten.</translation>
    </message>
    <message>
        <source>hit rate</source>
        <translation>Trefferrate</translation>
    </message>
    <message>
        <source>false-alarm rate</source>
        <translation>Fehlalarmrate</translation>
    </message>
    <message>
        <source>ball model trained</source>
        <translation>Ballmodell trainiert</translation>
    </message>
    <message>
        <source>Open a rendered recording to see the new model&apos;s hit and false-alarm rates beside the previous one&apos;s.</source>
        <translation>Öffnen Sie eine gerenderte Aufnahme, um Treffer- und Fehlalarmrate des neuen Modells neben denen des bisherigen zu sehen.</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Proben</translation>
    </message>
    <message>
        <source>Scoring the new and the previous model on this recording: %1 % done...</source>
        <translation>Das neue und das vorige Modell werden auf dieser Aufnahme bewertet: %1 % erledigt ...</translation>
    </message>
</context>
<context>
    <name>sv::widgets::StageTableModel</name>
    <message>
        <source>total</source>
        <translation>gesamt</translation>
    </message>
    <message>
        <source>Stage</source>
        <translation>Stufe</translation>
    </message>
    <message>
        <source>Min (ms)</source>
        <translation>Min (ms)</translation>
    </message>
    <message>
        <source>Median (ms)</source>
        <translation>Median (ms)</translation>
    </message>
    <message>
        <source>Max (ms)</source>
        <translation>Max (ms)</translation>
    </message>
    <message>
        <source>Last (ms)</source>
        <translation>Letzte (ms)</translation>
    </message>
</context>
<context>
    <name>sv::widgets::TransportBar</name>
    <message>
        <source>Play / pause (Space)</source>
        <translation>Abspielen / anhalten (Leertaste)</translation>
    </message>
    <message>
        <source>One frame back (Left)</source>
        <translation>Ein Bild zurück (Pfeil links)</translation>
    </message>
    <message>
        <source>One frame forward (Right)</source>
        <translation>Ein Bild vor (Pfeil rechts)</translation>
    </message>
    <message>
        <source>Seek</source>
        <translation>Springen</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Tempo:</translation>
    </message>
    <message>
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <source>Playback speed of files (max: as fast as the pipeline runs)</source>
        <translation>Abspieltempo von Dateien (max: so schnell die Pipeline läuft)</translation>
    </message>
    <message>
        <source>Loop</source>
        <translation>Endlos</translation>
    </message>
    <message>
        <source>Stop recording</source>
        <translation>Aufnahme beenden</translation>
    </message>
    <message>
        <source>Record</source>
        <translation>Aufnehmen</translation>
    </message>
    <message>
        <source>Record what the camera sees into a recording folder (frames with time stamps and poses)</source>
        <translation>Aufnehmen, was die Kamera sieht, in einen Aufnahmeordner (Bilder mit Zeitstempeln und Posen)</translation>
    </message>
    <message>
        <source>waiting for a frame</source>
        <translation>warte auf ein Bild</translation>
    </message>
    <message>
        <source>no input</source>
        <translation>keine Eingabe</translation>
    </message>
    <message>
        <source>frame %1 / %2  ·  %3 s</source>
        <translation>Bild %1 / %2  ·  %3 s</translation>
    </message>
    <message>
        <source>frame %1  ·  %2 s</source>
        <translation>Bild %1  ·  %2 s</translation>
    </message>
    <message>
        <source>Stop recording (%1 frames)</source>
        <translation>Aufnahme beenden (%1 Bilder)</translation>
    </message>
    <message>
        <source>● connecting to %1</source>
        <translation>● verbinde mit %1</translation>
    </message>
    <message>
        <source>● connected: %1</source>
        <translation>● verbunden: %1</translation>
    </message>
    <message>
        <source>● reconnecting to %1</source>
        <translation>● verbinde neu mit %1</translation>
    </message>
    <message>
        <source>● failed: %1</source>
        <translation>● fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Record into a new folder</source>
        <translation>In einen neuen Ordner aufnehmen</translation>
    </message>
</context>
<context>
    <name>sv::widgets::ViewTableModel</name>
    <message>
        <source>View</source>
        <translation>Ansicht</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <source>RMS px</source>
        <translation>RMS px</translation>
    </message>
</context>
</TS>
