<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-lodestone-project">
    <comment>Lodestone project</comment>
    <sub-class-of type="application/vnd.sqlite3"/>
    <glob pattern="*.lodestone"/>
  </mime-type>
</mime-info>
