<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE params SYSTEM "/tmp/tqdir/remps-torcs-rsPs8w/data/config/params.dtd">
<?xml-stylesheet type="text/xsl" href="file:////tmp/tqdir/remps-torcs-rsPs8w/data/config/style.xsl"?>

<params name="Results">
  <section name="Header">
    <attnum name="date" val="1.79747e+09"/>
  </section>

  <section name="Current">
    <attnum name="current track" val="1"/>
    <attnum name="current race" val="1"/>
    <attnum name="current driver" val="1"/>
  </section>

  <section name="Forza">
    <section name="Drivers">
      <section name="1">
        <attstr name="dll name" val="berniw"/>
        <attnum name="index" val="4"/>
      </section>

    </section>

    <section name="Results">
      <section name="Quick Race">
        <attnum name="laps" val="1"/>
        <section name="Rank">
          <section name="1">
            <attstr name="name" val="berniw 4"/>
            <attstr name="car" val="car2-trb1"/>
            <attnum name="index" val="0"/>
            <attnum name="laps" val="1"/>
            <attnum name="time" val="97.398"/>
            <attnum name="penaltytime" val="0"/>
            <attnum name="best lap time" val="97.398"/>
            <attnum name="top speed" val="84.3236"/>
            <attnum name="dammages" val="0"/>
            <attnum name="pits stops" val="0"/>
            <attstr name="module" val="berniw"/>
            <attnum name="idx" val="4"/>
            <attnum name="points" val="0"/>
          </section>

        </section>

      </section>

    </section>

  </section>

  <section name="Standings">
    <section name="1">
      <attstr name="name" val="berniw 4"/>
      <attstr name="module" val="berniw"/>
      <attnum name="idx" val="4"/>
      <attnum name="points" val="0"/>
    </section>

  </section>

</params>
