# expect: 2:1 file
- hfdea: 1
- name: m
