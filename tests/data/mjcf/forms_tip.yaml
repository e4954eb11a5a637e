# forms.xml with its chain ending at the site "tip" (tests/derive/test_mjcf.py).
name: forms
notes: Orientation forms, several joints per body, joint ref; a test file, not a robot.
mjcf: forms.xml
tip_link: tip
