"""exurotor.builders"""
