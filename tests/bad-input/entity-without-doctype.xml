<?xml version="1.0"?>
<dutycycle xmlns="urn:slewlife:dutycycle:1" name="x">&undefined;</dutycycle>
