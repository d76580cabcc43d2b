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
        <source>raise this panel: pipeline, colours or parameters</source>
        <translation>dieses Panel in den Vordergrund holen: pipeline, colours oder parameters</translation>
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
        <source>--panel %1: no such panel (pipeline, colours, parameters)</source>
        <translation>--panel %1: kein solches Panel (pipeline, colours, parameters)</translation>
    </message>
    <message>
        <source>The last camera file could not be read: %1</source>
        <translation>Die zuletzt benutzte Kameradatei konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>The last pipeline config could not be read, the defaults are used: %1</source>
        <translation>Die zuletzt benutzte Pipeline-Konfiguration konnte nicht gelesen werden, es gelten die Standardwerte: %1</translation>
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
        <source>Config: %1%2  |  %3 parameters differ from the defaults</source>
        <translation>Konfiguration: %1%2  |  %3 Parameter weichen vom Standard ab</translation>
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
</TS>
