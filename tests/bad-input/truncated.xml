<?xml version="1.0" encoding="UTF-8"?>
<dutycycle xmlns="urn:slewlife:dutycycle:1" name="salinic-digging">
  <machine>
    <gravity>0 0 -9.81</gravity>
    <ring-to-slew-axis>0 0 0.76</ring-to-slew-axis>
    <body name="platform" mass="6420">
      <axis>0 0 1</axis>
      <centre length="0.61" angle="3.49305"/>
      <next-joint length="0.05" angle="0"/>
      <inertia xx="0" yy="0" zz="0"/>
    </body>
    