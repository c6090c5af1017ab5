{ "name": "wrong_ext", "passes": [] }
