<dutycycle xmlns="urn:slewlife:dutycycle:1" name="x">
  <machine>
    <ring-to-slew-axis>0 0 0.76</ring-to-slew-axis>
    <body name="platform" mass="6420">
      <axis>0 0 1</axis>
      <centre>0 0 0</centre>
      <inertia xx="1000" yy="1000" zz="1000"/>
    </body>
  </machine>
  <cycle name="c" step="0.1">
    <phase name="p" duration="1">
      <joint body="platform"><polynomial>0 0.1</polynomial></joint>
    </phase>
  </cycle>
  <bearing name="B1" type="crossed-roller" pitch-diameter="1000" unit="mm">
    <geometry element-diameter="30" elements-per-row="90" rows="1" contact-angle="45" unit="mm" angle-unit="deg" roller-length="28"/>
    <raceway unit="mm" profile-load="1000"/>
    <ratings Ca="500" C0a="1500" unit="kN"/>
  </bearing>
  <duty hours-per-year="1500" target-years="10">
    <use cycle="c" share="1" cycles-per-hour="150"/>
  </duty>
</dutycycle>
