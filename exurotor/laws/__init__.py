"""exurotor.laws"""
