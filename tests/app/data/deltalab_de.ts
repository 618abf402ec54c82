<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<!-- A course's translation as the Translations tests load it: a few strings of the pendant in
     German (lrelease makes deltalab_de.qm of it at build time). -->
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>MainWindow</name>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;User guide</source>
        <translation>&amp;Benutzerhandbuch</translation>
    </message>
</context>
<context>
    <name>deltalab::app::UserGuideWindow</name>
    <message>
        <source>DeltaLab user guide</source>
        <translation>DeltaLab-Benutzerhandbuch</translation>
    </message>
</context>
</TS>
