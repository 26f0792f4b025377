"""exurotor.control"""
