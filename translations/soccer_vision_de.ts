<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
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
        <source>Cannot open input</source>
        <translation>Eingabe kann nicht geöffnet werden</translation>
    </message>
</context>
</TS>
