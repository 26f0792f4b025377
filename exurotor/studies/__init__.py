"""exurotor.studies"""
