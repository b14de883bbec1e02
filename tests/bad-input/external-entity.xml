<?xml version="1.0"?>
<!DOCTYPE dutycycle [
  <!ENTITY xxe SYSTEM "file:///etc/passwd">
]>
<dutycycle xmlns="urn:slewlife:dutycycle:1" name="&xxe;"/>
