quoted: {"<<": 4}
